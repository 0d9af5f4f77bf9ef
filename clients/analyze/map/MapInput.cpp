#include "clients/analyze/map/MapInput.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/fusion/ThermalMapFile.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/fusion/TileCodec.hpp"
#include "common/mapio/PlyReader.hpp"
#include "common/mcap/McapError.hpp"
#include "common/mcap/McapReader.hpp"

namespace thermolio::analyze {

namespace {

void require_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw MapInputError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw MapInputError(path + ": is a folder, not a file");
}

LoadedMap from_map_file(const std::string& path) {
  require_file(path);
  LoadedMap out;
  out.path = path;
  out.kind = "map";
  try {
    const fusion::ThermalVoxelMap map = fusion::load_map(path);
    out.voxels = map.all_voxels();
    out.tiles = map.tile_count();
  } catch (const std::exception& e) {
    throw MapInputError(e.what());  // load_map names the file and the offset
  }
  return out;
}

LoadedMap from_cloud_file(const std::string& path) {
  require_file(path);
  LoadedMap out;
  out.path = path;
  out.kind = "cloud";
  try {
    out.voxels = mapio::read_ply(path);
  } catch (const std::exception& e) {
    throw MapInputError(e.what());  // read_ply names the file
  }
  return out;
}

// The newest revision of one tile, as received.
struct TileMessage {
  uint64_t revision = 0;
  int64_t stamp_ns = 0;
  uint64_t message_index = 0;
  std::vector<uint8_t> draco;
};

using TileId =
    std::tuple<std::string, std::string, int32_t, int32_t, int32_t>;  // device, session, ix, iy, iz

LoadedMap from_recording(const std::string& path, const std::string& device_filter,
                         const std::function<void(const std::string&)>& progress) {
  require_file(path);
  LoadedMap out;
  out.path = path;
  out.kind = "recording";
  const std::string tile_topic(dds::topic_spec(dds::TopicId::MapTile).name);
  std::map<TileId, TileMessage> newest;
  uint64_t tile_messages = 0;
  try {
    const mcap::McapReader reader(path);
    std::set<uint16_t> tile_channels;
    std::set<std::string> topics;
    for (const auto& [id, channel] : reader.channels()) {
      topics.insert(channel.topic);
      if (channel.topic == tile_topic) tile_channels.insert(id);
    }
    if (tile_channels.empty()) {
      std::string list;
      for (const auto& t : topics) list += (list.empty() ? "" : ", ") + t;
      throw MapInputError(
          path + ": no " + tile_topic +
          " messages in this recording (topics: " + (list.empty() ? "none" : list) +
          "); record with the daemon's fusion on, reprocess it with thermolio-daemon --replay " +
          "--map-out MAP.ply, or export a saved map.tlmap with --map");
    }
    const uint64_t total = reader.statistics().message_count;
    auto cursor = reader.messages();
    uint64_t index = 0;
    auto last_report = std::chrono::steady_clock::now();
    while (const mcap::MessageView* m = cursor.next()) {
      ++index;
      if (progress && std::chrono::steady_clock::now() - last_report > std::chrono::seconds(2)) {
        last_report = std::chrono::steady_clock::now();
        char line[160];
        if (total > 0) {
          std::snprintf(line, sizeof(line), "reading %s: %.0f %% of %llu messages, %zu tiles so far",
                        path.c_str(), 100.0 * double(index) / double(total),
                        static_cast<unsigned long long>(total), newest.size());
        } else {
          std::snprintf(line, sizeof(line), "reading %s: %llu messages, %zu tiles so far", path.c_str(),
                        static_cast<unsigned long long>(index), newest.size());
        }
        progress(line);
      }
      if (!tile_channels.count(m->channel_id)) continue;
      ++tile_messages;
      const std::span<const uint8_t> cdr(reinterpret_cast<const uint8_t*>(m->data.data()), m->data.size());
      const std::string what = path + " message " + std::to_string(index);
      dds::Owned<thermolio_msg_MapTile> tile;
      try {
        tile = dds::decode_cdr<thermolio_msg_MapTile>(cdr, what);
      } catch (const std::exception& e) {
        throw MapInputError(e.what());
      }
      const thermolio_msg_MapTile& t = *tile.get();
      const std::string device(dds::view(t.device_id));
      if (!device_filter.empty() && device != device_filter) continue;
      TileId id{device, std::string(dds::view(t.session_id)), t.tile_ix, t.tile_iy, t.tile_iz};
      auto [it, inserted] = newest.try_emplace(id);
      if (!inserted && t.revision <= it->second.revision) continue;
      const auto bytes = dds::elements(t.draco);
      it->second = {t.revision, t.stamp_ns, index, std::vector<uint8_t>(bytes.begin(), bytes.end())};
    }
    if (!cursor.error().empty()) {
      out.notes.push_back("the recording stops early (" + cursor.error() +
                          "); used the tiles before that point");
    }
  } catch (const mcap::McapError& e) {
    throw MapInputError(e.what());
  }
  if (newest.empty()) {
    throw MapInputError(path + ": " + std::to_string(tile_messages) + " " + tile_topic +
                        " messages but none" +
                        (device_filter.empty() ? "" : " of device '" + device_filter + "'"));
  }
  // One rig, one session: tiles of different rigs or map sessions are in different world frames.
  std::set<std::string> devices;
  for (const auto& [id, msg] : newest) devices.insert(std::get<0>(id));
  if (devices.size() > 1) {
    std::string list;
    for (const auto& d : devices) list += (list.empty() ? "" : ", ") + d;
    throw MapInputError(path + ": map tiles of several rigs (" + list + "); choose one with --device");
  }
  out.device_id = *devices.begin();
  std::map<std::string, int64_t> session_stamp;
  for (const auto& [id, msg] : newest) {
    auto& s = session_stamp[std::get<1>(id)];
    s = std::max(s, msg.stamp_ns);
  }
  out.session_id = session_stamp.begin()->first;
  for (const auto& [session, stamp] : session_stamp) {
    if (stamp > session_stamp[out.session_id]) out.session_id = session;
  }
  std::size_t ignored = 0;
  for (const auto& [id, msg] : newest) {
    if (std::get<1>(id) != out.session_id) {
      ++ignored;
      continue;
    }
    std::vector<fusion::VoxelRecord> voxels;
    try {
      voxels = fusion::decode_tile(msg.draco, msg.stamp_ns);
    } catch (const std::exception& e) {
      throw MapInputError(path + " message " + std::to_string(msg.message_index) + ": map tile (" +
                          std::to_string(std::get<2>(id)) + ", " + std::to_string(std::get<3>(id)) + ", " +
                          std::to_string(std::get<4>(id)) + ") revision " + std::to_string(msg.revision) +
                          " does not decode: " + e.what());
    }
    out.voxels.insert(out.voxels.end(), voxels.begin(), voxels.end());
    ++out.tiles;
  }
  if (ignored > 0) {
    out.notes.push_back(std::to_string(ignored) + " tiles of older map sessions ignored (used session '" +
                        out.session_id + "', the newest)");
  }
  return out;
}

}  // namespace

LoadedMap load_map_input(const MapSource& source, const std::function<void(const std::string&)>& progress) {
  const int given = !source.map_path.empty() + !source.recording_path.empty() + !source.cloud_path.empty();
  if (given != 1) throw MapInputError("give exactly one of --map, --recording, --cloud");
  if (!source.map_path.empty()) return from_map_file(source.map_path);
  if (!source.cloud_path.empty()) return from_cloud_file(source.cloud_path);
  return from_recording(source.recording_path, source.device_id, progress);
}

}  // namespace thermolio::analyze
