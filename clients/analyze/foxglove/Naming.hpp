#pragma once
// Names of the Foxglove frames and topics `thermolio-analyze foxglove` writes.
//
// Frames of one rig: the pose's own frame_id (the LIO world, "world") -> "body" (the IMU) -> "lidar" and
// "camera". A recording of several rigs holds several unrelated trees, so then every frame and topic of a rig
// carries its device id ("rig-1/body", "foxglove/rig-1/pose"); one rig's stay short ("body",
// "foxglove/pose") because that is what a user types in Foxglove's panels.
#include <string>
#include <string_view>

namespace thermolio::analyze::foxglove {

inline constexpr std::string_view kBodyFrame = "body";
inline constexpr std::string_view kLidarFrame = "lidar";
inline constexpr std::string_view kCameraFrame = "camera";
inline constexpr std::string_view kDefaultWorldFrame = "world";  // when a pose names no frame
// All rigs' transforms share one topic (Foxglove merges every FrameTransforms topic into one tree anyway).
inline constexpr std::string_view kTransformTopic = "foxglove/tf";

class Naming {
 public:
  explicit Naming(bool prefix_with_device) : prefix_(prefix_with_device) {}

  bool prefixed() const { return prefix_; }
  std::string frame(const std::string& device_id, std::string_view frame) const {
    return prefix_ ? device_id + "/" + std::string(frame) : std::string(frame);
  }
  // "foxglove/NAME", or "foxglove/DEVICE/NAME" with several rigs.
  std::string topic(const std::string& device_id, std::string_view name) const {
    return prefix_ ? "foxglove/" + device_id + "/" + std::string(name) : "foxglove/" + std::string(name);
  }

 private:
  bool prefix_;
};

}  // namespace thermolio::analyze::foxglove
