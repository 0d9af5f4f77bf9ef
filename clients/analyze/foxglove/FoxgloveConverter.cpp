#include "clients/analyze/foxglove/FoxgloveConverter.hpp"

#include <cmath>
#include <utility>

#include "clients/analyze/foxglove/FoxgloveCdr.hpp"
#include "clients/analyze/foxglove/ImageConversion.hpp"
#include "clients/analyze/foxglove/PointCloudPacking.hpp"
#include "clients/analyze/foxglove/Transforms.hpp"
#include "common/codec/ThermalCloudCodec.hpp"
#include "common/dds/Cdr.hpp"
#include "common/dds/Message.hpp"
#include "common/dds/TopicCatalogue.hpp"

namespace thermolio::analyze::foxglove {

namespace {

std::string_view topic_name(dds::TopicId id) { return dds::topic_spec(id).name; }

template <dds::Message T>
dds::Owned<T> decode_message(std::span<const uint8_t> cdr, const std::string& what) {
  try {
    return dds::decode_cdr<T>(cdr, what);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());  // decode_cdr names `what` and the type
  }
}

uint64_t interval_ns(double seconds) { return static_cast<uint64_t>(std::llround(seconds * 1e9)); }

bool due(const std::optional<uint64_t>& last_ns, uint64_t now_ns, uint64_t interval) {
  return !last_ns || now_ns < *last_ns || now_ns - *last_ns >= interval;
}

}  // namespace

FoxgloveConverter::FoxgloveConverter(const FoxgloveConfig& config, Naming naming, Sink sink)
    : config_(config), naming_(naming), sink_(std::move(sink)) {}

FoxgloveConverter::Rig& FoxgloveConverter::rig(const std::string& device_id) {
  auto it = rigs_.find(device_id);
  if (it == rigs_.end()) {
    it = rigs_.emplace(device_id, Rig(config_.trajectory_step_m)).first;
  }
  return it->second;
}

std::string FoxgloveConverter::world_frame(const std::string& device_id, std::string_view frame_id) {
  return naming_.frame(device_id, frame_id.empty() ? kDefaultWorldFrame : frame_id);
}

template <class Message>
void FoxgloveConverter::emit(const std::string& topic, const std::string& device_id, Times times,
                             const Message& message, const std::string& what) {
  FoxgloveOutput out{topic, SchemaName<Message>::value, device_id, times.log_ns, times.publish_ns, {}};
  try {
    out.cdr = encode(message);
  } catch (const std::invalid_argument& e) {
    throw BadInput(what + ": " + e.what());  // a stamp Foxglove's time cannot hold
  }
  ++counts_.written[topic];
  sink_(std::move(out));
}

void FoxgloveConverter::add(std::string_view topic, std::span<const uint8_t> cdr, uint64_t log_time_ns,
                            uint64_t publish_time_ns, const std::string& what) {
  const Times times{log_time_ns, publish_time_ns};
  if (!first_times_) first_times_ = times;
  if (topic == topic_name(dds::TopicId::Pose)) {
    add_pose(cdr, times, what);
  } else if (topic == topic_name(dds::TopicId::Calibration)) {
    add_calibration(cdr, times, what);
  } else if (topic == topic_name(dds::TopicId::Cloud)) {
    add_cloud(cdr, times, what);
  } else if (topic == topic_name(dds::TopicId::MapTile)) {
    if (config_.map != MapMode::Off) add_map_tile(cdr, times, what);
  } else if (topic == topic_name(dds::TopicId::ThermalImage)) {
    if (config_.images) add_thermal_image(cdr, times, what);
  }
}

void FoxgloveConverter::add_pose(std::span<const uint8_t> cdr, Times times, const std::string& what) {
  const auto message = decode_message<thermolio_msg_Pose>(cdr, what);
  const thermolio_msg_Pose& pose = *message;
  const std::string device(dds::view(pose.device_id));
  Rig& r = rig(device);
  r.world_frame = world_frame(device, dds::view(pose.frame_id));
  const std::string body = naming_.frame(device, kBodyFrame);

  FrameTransforms tf;
  tf.transforms.push_back(world_to_body(pose, r.world_frame, body, what));
  // The sensors ride along at every pose stamp, so that a lookup at any time of the body finds them too.
  if (r.body_to_sensors) {
    for (FrameTransform t : *r.body_to_sensors) {
      t.stamp_ns = pose.stamp_ns;
      tf.transforms.push_back(std::move(t));
    }
  }
  emit(std::string(kTransformTopic), "", times, tf, what);

  const Pose body_pose = tf.transforms.front().transform;
  emit(naming_.topic(device, "pose"), device, times, PoseInFrame{pose.stamp_ns, r.world_frame, body_pose},
       what);

  r.trajectory.add(body_pose);
  if (due(r.last_trajectory_ns, times.log_ns, interval_ns(config_.trajectory_interval_s))) {
    r.last_trajectory_ns = times.log_ns;
    emit(naming_.topic(device, "trajectory"), device, times,
         PosesInFrame{pose.stamp_ns, r.world_frame, r.trajectory.poses()}, what);
  }
}

void FoxgloveConverter::add_calibration(std::span<const uint8_t> cdr, Times times, const std::string& what) {
  const auto message = decode_message<thermolio_msg_Calibration>(cdr, what);
  const thermolio_msg_Calibration& calibration = *message;
  const std::string device(dds::view(calibration.device_id));
  Rig& r = rig(device);
  const SensorFrames frames{naming_.frame(device, kBodyFrame), naming_.frame(device, kLidarFrame),
                            naming_.frame(device, kCameraFrame)};
  r.body_to_sensors = body_to_sensors(calibration, frames, calibration.stamp_ns, what);
  emit(std::string(kTransformTopic), "", times,
       FrameTransforms{{r.body_to_sensors->begin(), r.body_to_sensors->end()}}, what);
}

void FoxgloveConverter::add_cloud(std::span<const uint8_t> cdr, Times times, const std::string& what) {
  const auto message = decode_message<thermolio_msg_Cloud>(cdr, what);
  const thermolio_msg_Cloud& cloud = *message;
  const bool thermal = cloud.has_temperature;
  if (!(thermal ? config_.thermal_clouds : config_.lidar_clouds)) {
    ++counts_.clouds_not_selected;
    return;
  }
  const std::string device(dds::view(cloud.device_id));
  Rig& r = rig(device);
  const std::string topic = naming_.topic(device, thermal ? "thermal_cloud" : "lidar_cloud");
  std::optional<uint64_t> last;
  if (auto it = r.last_cloud_ns.find(topic); it != r.last_cloud_ns.end()) last = it->second;
  if (config_.max_cloud_rate_hz > 0 &&
      !due(last, times.log_ns, interval_ns(1.0 / config_.max_cloud_rate_hz))) {
    ++counts_.clouds_over_rate;
    return;
  }
  codec::ThermalCloud points;
  try {
    points = codec::decode(dds::elements(cloud.draco));
  } catch (const std::exception& e) {
    throw BadInput(what + ": the cloud's Draco bytes do not decode: " + e.what());
  }
  r.last_cloud_ns[topic] = times.log_ns;
  emit(topic, device, times,
       pack_point_cloud(points, cloud.stamp_ns, world_frame(device, dds::view(cloud.frame_id)),
                        config_.all_attributes),
       what);
}

void FoxgloveConverter::add_map_tile(std::span<const uint8_t> cdr, Times times, const std::string& what) {
  const auto message = decode_message<thermolio_msg_MapTile>(cdr, what);
  const thermolio_msg_MapTile& tile = *message;
  const std::string device(dds::view(tile.device_id));
  Rig& r = rig(device);
  codec::ThermalCloud voxels;
  try {
    voxels = codec::decode(dds::elements(tile.draco));
  } catch (const std::exception& e) {
    throw BadInput(what + ": map tile (" + std::to_string(tile.tile_ix) + ", " +
                   std::to_string(tile.tile_iy) + ", " + std::to_string(tile.tile_iz) + ") revision " +
                   std::to_string(tile.revision) + " does not decode: " + e.what());
  }
  const auto update = r.map.update(std::string(dds::view(tile.session_id)), tile.tile_ix, tile.tile_iy,
                                   tile.tile_iz, tile.revision, std::move(voxels));
  if (update == MapAccumulator::Update::Stale) {
    ++counts_.stale_tiles;
    return;
  }
  if (update == MapAccumulator::Update::NewSession) ++counts_.map_sessions_dropped;
  r.map_changed = true;
  r.last_tile_log_ns = times.log_ns;
  r.last_tile_publish_ns = times.publish_ns;
  r.last_tile_stamp_ns = tile.stamp_ns;
  if (config_.map == MapMode::Growing &&
      due(r.last_map_ns, times.log_ns, interval_ns(config_.map_interval_s))) {
    emit_map(device, r, times, tile.stamp_ns, what);
  }
}

void FoxgloveConverter::emit_map(const std::string& device_id, Rig& r, Times times, int64_t stamp_ns,
                                 const std::string& what) {
  const std::string frame = r.world_frame.empty() ? world_frame(device_id, "") : r.world_frame;
  emit(naming_.topic(device_id, "map"), device_id, times,
       pack_point_cloud(r.map.whole_map(), stamp_ns, frame, config_.all_attributes), what);
  r.last_map_ns = times.log_ns;
  r.map_changed = false;
}

void FoxgloveConverter::add_thermal_image(std::span<const uint8_t> cdr, Times times,
                                          const std::string& what) {
  const auto message = decode_message<thermolio_msg_ThermalImage>(cdr, what);
  const thermolio_msg_ThermalImage& image = *message;
  const std::string device(dds::view(image.device_id));
  auto converted = compressed_image_of(image, naming_.frame(device, kCameraFrame));
  if (!converted) {
    ++counts_.images_skipped[std::string(dds::view(image.encoding))];
    return;
  }
  emit(naming_.topic(device, "thermal_image"), device, times, *converted, what);
}

void FoxgloveConverter::finish() {
  for (auto& [device, r] : rigs_) {
    if (!r.map_changed) continue;
    const std::string what = "the final map of " + device;
    if (config_.map == MapMode::Final) {
      emit_map(device, r, *first_times_, static_cast<int64_t>(first_times_->log_ns), what);
    } else if (config_.map == MapMode::Growing) {
      emit_map(device, r, {r.last_tile_log_ns, r.last_tile_publish_ns}, r.last_tile_stamp_ns, what);
    }
  }
}

}  // namespace thermolio::analyze::foxglove
