#pragma once
// One rig's current thermal model as the gateway holds it: the newest revision of every map tile of the rig's
// current session, each as the ready-to-send frame (shared with the pages' queues) — the gateway never
// decodes a tile to serve it.
// The current session: tiles are keyed by session too, and a late-joining reader of the transient-local
// map_tile topic may receive tiles of older sessions the rig still holds. The model follows the session whose
// newest tile is the newest: a tile of another session replaces the model only if it is newer than every tile
// held; older ones are ignored.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "clients/view/Frame.hpp"

namespace thermolio::view {

using TileIndex = std::array<std::int32_t, 3>;

struct StoredTile {
  TileIndex key{};
  std::uint64_t revision = 0;
  std::int64_t stamp_ns = 0;
  float tile_size_m = 0;
  std::uint32_t voxel_count = 0;
  FramePtr frame;                  // the `tile` binary frame
  std::size_t payload_offset = 0;  // where the Draco bytes start in frame->bytes

  std::span<const std::uint8_t> draco() const;
};

class ModelStore {
 public:
  enum class Update { kIgnored, kStored, kNewSession };
  Update update(const std::string& session_id, StoredTile tile);

  const std::string& session_id() const { return session_id_; }
  std::size_t tile_count() const { return tiles_.size(); }
  std::uint64_t voxel_count() const;
  // Every tile, the ones whose centre is nearest `position_m` first (ties by key, so the order is stable).
  std::vector<const StoredTile*> nearest_first(const std::array<double, 3>& position_m) const;
  void clear();

 private:
  std::string session_id_;
  std::int64_t newest_stamp_ns_ = 0;
  std::map<TileIndex, StoredTile> tiles_;
};

}  // namespace thermolio::view
