#pragma once
// Turns our messages into Foxglove's, one message at a time in file order, single-threaded and without I/O
// (FoxgloveRecording.hpp feeds it from a file). What comes out, per rig (Naming.hpp for the names):
//
//   thermolio/pose          -> foxglove/tf (FrameTransforms: world -> body, and body -> lidar, camera once
//                              a calibration was seen), foxglove/pose (PoseInFrame), foxglove/trajectory
//                              (PosesInFrame: the path so far, every trajectory_interval_s)
//   thermolio/calibration   -> foxglove/tf (body -> lidar, body -> camera)
//   thermolio/cloud         -> foxglove/thermal_cloud (scans with temperatures) or foxglove/lidar_cloud
//                              (PointCloud in the cloud's frame, the LIO world)
//   thermolio/map_tile      -> foxglove/map (PointCloud of the whole map; MapMode)
//   thermolio/thermal_image -> foxglove/thermal_image (CompressedImage, frame camera)
//
// Every output message has the log time (and publish time) of the message it came from, except the map
// messages that finish() writes: Growing's last state at the last tile's time, Final's map at the first
// message's log time (also its stamp, so that Foxglove finds the transforms of that moment for it).
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "clients/analyze/foxglove/BadInput.hpp"
#include "clients/analyze/foxglove/FoxgloveConfig.hpp"
#include "clients/analyze/foxglove/FoxgloveMessages.hpp"
#include "clients/analyze/foxglove/MapAccumulator.hpp"
#include "clients/analyze/foxglove/Naming.hpp"
#include "clients/analyze/foxglove/TrajectoryAccumulator.hpp"

namespace thermolio::analyze::foxglove {

struct FoxgloveOutput {
  std::string topic;
  std::string_view schema_name;  // "foxglove::PointCloud", ...
  std::string device_id;         // "" on foxglove/tf (shared by every rig)
  uint64_t log_time_ns = 0;
  uint64_t publish_time_ns = 0;
  std::vector<uint8_t> cdr;
};

// What the conversion did, for the summary.
struct ConversionCounts {
  std::map<std::string, uint64_t> written;         // per output topic
  uint64_t clouds_over_rate = 0;                   // left out by max_cloud_rate_hz
  uint64_t clouds_not_selected = 0;                // thermal or lidar clouds switched off
  uint64_t stale_tiles = 0;                        // a revision not newer than one already seen
  uint64_t map_sessions_dropped = 0;               // a rig started a new map: the old tiles were dropped
  std::map<std::string, uint64_t> images_skipped;  // per encoding not converted ("png16", ...)
};

class FoxgloveConverter {
 public:
  using Sink = std::function<void(FoxgloveOutput&&)>;

  FoxgloveConverter(const FoxgloveConfig& config, Naming naming, Sink sink);

  // One message of `topic` (a channel's topic; topics we do not convert are ignored). `what` names it in
  // errors ("run.mcap message 123"). Throws BadInput for a message that does not
  // decode or convert.
  void add(std::string_view topic, std::span<const uint8_t> cdr, uint64_t log_time_ns,
           uint64_t publish_time_ns, const std::string& what);
  // After the last message: the map messages that wait for the end (see above).
  void finish();

  const ConversionCounts& counts() const { return counts_; }

 private:
  struct Rig {
    explicit Rig(double trajectory_step_m) : trajectory(trajectory_step_m) {}
    std::string world_frame;  // the pose's frame_id, once a pose was seen
    std::optional<std::array<FrameTransform, 2>> body_to_sensors;
    TrajectoryAccumulator trajectory;
    std::optional<uint64_t> last_trajectory_ns;
    std::map<std::string, uint64_t> last_cloud_ns;  // per cloud topic
    MapAccumulator map;
    bool map_changed = false;  // since the last map message
    std::optional<uint64_t> last_map_ns;
    uint64_t last_tile_log_ns = 0, last_tile_publish_ns = 0;
    int64_t last_tile_stamp_ns = 0;
  };
  struct Times {
    uint64_t log_ns, publish_ns;
  };

  Rig& rig(const std::string& device_id);
  std::string world_frame(const std::string& device_id, std::string_view frame_id);
  template <class Message>
  void emit(const std::string& topic, const std::string& device_id, Times times, const Message& message,
            const std::string& what);

  void add_pose(std::span<const uint8_t> cdr, Times times, const std::string& what);
  void add_calibration(std::span<const uint8_t> cdr, Times times, const std::string& what);
  void add_cloud(std::span<const uint8_t> cdr, Times times, const std::string& what);
  void add_map_tile(std::span<const uint8_t> cdr, Times times, const std::string& what);
  void add_thermal_image(std::span<const uint8_t> cdr, Times times, const std::string& what);
  void emit_map(const std::string& device_id, Rig& rig, Times times, int64_t stamp_ns,
                const std::string& what);

  FoxgloveConfig config_;
  Naming naming_;
  Sink sink_;
  std::map<std::string, Rig> rigs_;
  std::optional<Times> first_times_;  // of the first message given
  ConversionCounts counts_;
};

}  // namespace thermolio::analyze::foxglove
