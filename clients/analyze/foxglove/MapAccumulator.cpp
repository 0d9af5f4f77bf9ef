#include "clients/analyze/foxglove/MapAccumulator.hpp"

#include <vector>

#include "common/codec/CloudAttributes.hpp"

namespace thermolio::analyze::foxglove {

MapAccumulator::Update MapAccumulator::update(const std::string& session_id, int32_t ix, int32_t iy,
                                              int32_t iz, uint64_t revision, codec::ThermalCloud voxels) {
  Update result = Update::Applied;
  if (session_id != session_id_) {
    result = tiles_.empty() ? Update::Applied : Update::NewSession;
    tiles_.clear();
    session_id_ = session_id;
  }
  auto [it, inserted] = tiles_.try_emplace({ix, iy, iz});
  if (!inserted && revision <= it->second.revision) return Update::Stale;
  voxels.time_s.clear();
  voxels.first_time_s.clear();
  voxels.last_time_s.clear();
  it->second = {revision, std::move(voxels)};
  return result;
}

std::size_t MapAccumulator::voxel_count() const {
  std::size_t n = 0;
  for (const auto& [key, tile] : tiles_) n += tile.voxels.size();
  return n;
}

codec::ThermalCloud MapAccumulator::whole_map() const {
  codec::ThermalCloud out;
  out.position_m.reserve(voxel_count());
  for (const auto& [key, tile] : tiles_) {
    out.position_m.insert(out.position_m.end(), tile.voxels.position_m.begin(), tile.voxels.position_m.end());
  }
  for (const codec::CloudAttributeSpec& spec : codec::kCloudAttributes) {
    if (spec.column == nullptr) continue;
    bool everywhere = !tiles_.empty();
    for (const auto& [key, tile] : tiles_) everywhere = everywhere && !(tile.voxels.*spec.column).empty();
    if (!everywhere) continue;
    std::vector<float>& column = out.*spec.column;
    column.reserve(out.size());
    for (const auto& [key, tile] : tiles_) {
      const std::vector<float>& own = tile.voxels.*spec.column;
      column.insert(column.end(), own.begin(), own.end());
    }
  }
  return out;
}

}  // namespace thermolio::analyze::foxglove
