#pragma once
// What `thermolio-analyze foxglove` adds to a recording, and how often. Rates and intervals are in log time
// (the recording's clock), so the output is the same however fast the conversion runs.
namespace thermolio::analyze::foxglove {

// How map tiles reach Foxglove's 3D panel, which draws the newest message of a topic (unless its decay
// time is set): each message on foxglove/map is the whole map of one rig, never a single tile.
enum class MapMode {
  Growing,  // the map as it grew: whole-map messages at most every map_interval_s, and the final state
  Final,    // the final map once, logged at the recording's start, so it stands during the whole playback
  Off,
};

struct FoxgloveConfig {
  // thermolio/cloud scans that carry temperatures (the fusion's painted scans) -> foxglove/thermal_cloud.
  bool thermal_clouds = true;
  // thermolio/cloud scans without temperatures (the LIO's deskewed scans) -> foxglove/lidar_cloud. Off by
  // default: as large as the recording's clouds themselves.
  bool lidar_clouds = false;
  // At most this many clouds per second per cloud topic and rig; 0: every one.
  double max_cloud_rate_hz = 0.0;
  MapMode map = MapMode::Growing;
  // Growing: at least this much log time between two whole-map messages of a rig. Each one holds the
  // whole map (16 bytes per voxel before compression): a 1 M voxel map every 5 s adds ~3 MB/s.
  double map_interval_s = 5.0;
  // thermolio/thermal_image previews ("png", "jpeg") -> foxglove/thermal_image.
  bool images = true;
  // At least this much log time between two foxglove/trajectory messages (the path so far) of a rig.
  double trajectory_interval_s = 1.0;
  // The path keeps a pose once the body has moved this far from the last pose kept (rotations alone are
  // not kept: the path is a line).
  double trajectory_step_m = 0.05;
  // Clouds also carry every other attribute they have (time_s, temperature_std_c, observations, ...), not
  // only temperature_c and intensity.
  bool all_attributes = false;
};

}  // namespace thermolio::analyze::foxglove
