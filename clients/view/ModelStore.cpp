#include "clients/view/ModelStore.hpp"

#include <algorithm>
#include <utility>

namespace thermolio::view {

std::span<const std::uint8_t> StoredTile::draco() const {
  if (!frame || payload_offset > frame->bytes.size()) return {};
  return {reinterpret_cast<const std::uint8_t*>(frame->bytes.data()) + payload_offset,
          frame->bytes.size() - payload_offset};
}

ModelStore::Update ModelStore::update(const std::string& session_id, StoredTile tile) {
  Update result = Update::kStored;
  if (session_id != session_id_) {
    if (!tiles_.empty() && tile.stamp_ns <= newest_stamp_ns_) return Update::kIgnored;
    tiles_.clear();
    session_id_ = session_id;
    newest_stamp_ns_ = 0;
    result = Update::kNewSession;
  }
  auto it = tiles_.find(tile.key);
  if (it != tiles_.end() && it->second.revision >= tile.revision) return Update::kIgnored;
  newest_stamp_ns_ = std::max(newest_stamp_ns_, tile.stamp_ns);
  tiles_[tile.key] = std::move(tile);
  return result;
}

std::uint64_t ModelStore::voxel_count() const {
  std::uint64_t n = 0;
  for (const auto& [key, tile] : tiles_) n += tile.voxel_count;
  return n;
}

std::vector<const StoredTile*> ModelStore::nearest_first(const std::array<double, 3>& p) const {
  std::vector<std::pair<double, const StoredTile*>> order;
  order.reserve(tiles_.size());
  for (const auto& [key, tile] : tiles_) {
    double d2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double centre = (double(key[i]) + 0.5) * double(tile.tile_size_m);
      d2 += (centre - p[i]) * (centre - p[i]);
    }
    order.emplace_back(d2, &tile);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const StoredTile*> out;
  out.reserve(order.size());
  for (const auto& [d2, tile] : order) out.push_back(tile);
  return out;
}

void ModelStore::clear() {
  tiles_.clear();
  session_id_.clear();
  newest_stamp_ns_ = 0;
}

}  // namespace thermolio::view
