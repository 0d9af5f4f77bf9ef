#include "clients/analyze/report/AnomalyFrames.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "clients/analyze/report/HtmlWriter.hpp"
#include "clients/analyze/trajectory/Association.hpp"
#include "common/fusion/FrameFusion.hpp"
#include "common/geometry/SegmentCells.hpp"
#include "common/mcap/McapError.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/recording/RawTopics.hpp"
#include "common/util/Angles.hpp"
#include "common/util/Time.hpp"

namespace thermolio::analyze::report {

namespace {

// The body pose at `stamp_ns` and the body's angular rate there (from the bracketing poses); nullopt outside
// the trajectory.
struct BodyAt {
  Eigen::Isometry3d T_world_body;
  double angular_rate_rad_s = 0;
};
std::optional<BodyAt> body_at(const Trajectory& trajectory, int64_t stamp_ns) {
  if (trajectory.empty() || stamp_ns < trajectory.front().stamp_ns || stamp_ns > trajectory.back().stamp_ns)
    return std::nullopt;
  auto after = std::lower_bound(trajectory.begin(), trajectory.end(), stamp_ns,
                                [](const StampedPose& p, int64_t t) { return p.stamp_ns < t; });
  if (after == trajectory.begin()) ++after;
  if (after == trajectory.end()) return BodyAt{trajectory.back().pose(), 0.0};  // a single pose
  const StampedPose &a = *(after - 1), &b = *after;
  const double dt_s = 1e-9 * static_cast<double>(b.stamp_ns - a.stamp_ns);
  const double turn_rad = a.orientation.angularDistance(b.orientation);
  return BodyAt{interpolate_pose(a, b, stamp_ns), dt_s > 0 ? turn_rad / dt_s : 0.0};
}

std::string span_text(int64_t a_ns, int64_t b_ns) {
  return util::format_utc(a_ns) + " .. " + util::format_utc(b_ns);
}

}  // namespace

FrameView view_of(const Eigen::Vector3d& c, const Eigen::Vector3d& n, const Eigen::Isometry3d& T_world_cam,
                  double angular_rate_rad_s, const camera::PinholeCamera& camera,
                  const fusion::ObservationWeights& weights, const FrameChoiceConfig& config) {
  FrameView v;
  const Eigen::Vector3d p_cam = T_world_cam.inverse() * c;
  v.range_m = p_cam.norm();
  if (!(p_cam.z() > 0) || !(v.range_m <= config.max_range_m)) return v;
  const std::optional<Eigen::Vector2d> px = camera.project(p_cam);
  if (!px) return v;
  v.centroid_px = *px;
  const double mx = config.border_margin * camera.width_px(), my = config.border_margin * camera.height_px();
  if (px->x() < mx - 0.5 || px->x() > camera.width_px() - 0.5 - mx || px->y() < my - 0.5 ||
      px->y() > camera.height_px() - 0.5 - my)
    return v;
  const Eigen::Vector3d to_camera = (T_world_cam.translation() - c).normalized();
  const double cos_incidence = std::min(1.0, std::abs(n.normalized().dot(to_camera)));
  v.incidence_deg = std::acos(cos_incidence) * util::kDegPerRad;
  if (v.incidence_deg > config.max_incidence_deg) return v;
  v.weight = weights.incidence(cos_incidence) * weights.range(v.range_m) * weights.blur(angular_rate_rad_s);
  return v;
}

OcclusionCells::OcclusionCells(std::span<const fusion::VoxelRecord> voxels, double cell_m) : cell_m_(cell_m) {
  for (const fusion::VoxelRecord& v : voxels) {
    const Eigen::Vector3d s = v.position_m.cast<double>() / cell_m;
    if (geometry::has_voxel_key(s)) grid_.insert(geometry::voxel_key_of_scaled(s));
  }
}

bool OcclusionCells::blocks(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double start_margin_m,
                            double end_margin_m) const {
  const Eigen::Vector3d d = target - eye;
  const double length = d.norm();
  if (!(length > start_margin_m + end_margin_m)) return false;
  const Eigen::Vector3d dir = d / length;
  bool blocked = false;
  geometry::traverse_segment_cells(eye + start_margin_m * dir, target - end_margin_m * dir, cell_m_,
                                   [&](const geometry::VoxelKey& key) {
                                     blocked = grid_.find(key) != grid_.kNone;
                                     return !blocked;
                                   });
  return blocked;
}

radiometry::SurfaceCorrection session_surface_correction(const session::SessionFolder& session,
                                                         std::string& note) {
  const fusion::FusionConfig defaults;
  const radiometry::SurfaceCorrection fallback{defaults.emissivity, defaults.reflected_temperature_c};
  const std::string fallback_text = printf_string(" (emissivity %.2f, reflected %.1f \u00b0C)",
                                                  fallback.emissivity, fallback.reflected_temperature_c);
  if (!session.manifest.files.count("config")) {
    note = "the session saved no config.yaml: its frames are corrected with the fusion's defaults" +
           fallback_text;
    return fallback;
  }
  const std::string path = session.file("config").string();
  try {
    const YAML::Node fusion = YAML::LoadFile(path)["fusion"];
    if (!fusion || !fusion["emissivity"] || !fusion["reflected_temperature_c"]) {
      note = path + " has no fusion.emissivity or fusion.reflected_temperature_c: the fusion's defaults" +
             fallback_text;
      return fallback;
    }
    const radiometry::SurfaceCorrection c{fusion["emissivity"].as<double>(),
                                          fusion["reflected_temperature_c"].as<double>()};
    if (!(c.emissivity > 0 && c.emissivity <= 1) || !std::isfinite(c.reflected_temperature_c)) {
      note = path +
             ": fusion.emissivity or fusion.reflected_temperature_c out of range: the fusion's defaults" +
             fallback_text;
      return fallback;
    }
    return c;
  } catch (const YAML::Exception& e) {
    note = path + ": " + e.what() + ": the fusion's defaults" + fallback_text;
    return fallback;
  }
}

std::pair<int64_t, int64_t> recording_time_span(const std::filesystem::path& recording) {
  try {
    const mcap::McapReader reader(recording);
    const mcap::Statistics& s = reader.statistics();
    return {static_cast<int64_t>(s.message_start_time_ns), static_cast<int64_t>(s.message_end_time_ns)};
  } catch (const mcap::McapError& e) {
    throw RecordingError(std::string(e.what()) +
                         " (--recording wants the MCAP file the session was made from)");
  }
}

RecordingFrames choose_anomaly_frames(const std::filesystem::path& recording, const std::string& device_id,
                                      const Trajectory& trajectory, const rig::RigCalibration& rig,
                                      std::span<const AnomalyTarget> targets, const FrameChoiceConfig& config,
                                      const radiometry::SurfaceCorrection& correction,
                                      const OcclusionCells* occlusion) {
  const std::string file = recording.string();
  std::optional<mcap::McapReader> reader;
  try {
    reader.emplace(recording);
  } catch (const mcap::McapError& e) {
    throw RecordingError(std::string(e.what()) +
                         " (--recording wants the MCAP file the session was made from)");
  }
  const std::set<std::uint16_t> channels =
      recording::topic_channels(*reader, dds::TopicId::RawThermal, device_id);
  if (channels.empty()) {
    const bool any = !recording::topic_channels(*reader, dds::TopicId::RawThermal, "").empty();
    throw RecordingError(
        file + ": no raw/thermal frames" +
        (any ? " of device " + device_id + " (the session's; the recording's frames are another rig's)"
             : std::string(" (the raw thermal topic was not recorded)")));
  }
  const camera::PinholeCamera camera(rig.camera.intrinsics);
  const radiometry::RadiometricModel model(rig.camera.radiometry);
  const fusion::FusionConfig fusion_defaults;
  const fusion::ObservationWeights weights(fusion_defaults);
  const Eigen::Isometry3d T_body_cam = fusion::camera_from_body(rig.T_cam_lidar, rig.T_imu_lidar).inverse();

  RecordingFrames out;
  out.recording = recording;
  out.frames.resize(targets.size());
  struct Pixels {
    std::vector<uint16_t> dn;
    int width = 0, height = 0;
  };
  std::vector<std::shared_ptr<const Pixels>> chosen_pixels(targets.size());
  std::size_t index = 0;
  mcap::MessageCursor cursor = reader->messages();
  while (const mcap::MessageView* m = cursor.next()) {
    ++index;
    if (!channels.count(m->channel_id)) continue;
    const std::string what = file + " message " + std::to_string(index);
    std::optional<recording::RawThermalView> frame;
    try {
      frame.emplace(recording::decode_raw_thermal(recording::message_bytes(*m), what));
    } catch (const std::invalid_argument&) {
      ++out.malformed;
      continue;
    }
    const int64_t stamp_ns = frame->sample->stamp_ns;
    if (out.frames_read++ == 0) out.first_stamp_ns = stamp_ns;
    out.first_stamp_ns = std::min(out.first_stamp_ns, stamp_ns);
    out.last_stamp_ns = std::max(out.last_stamp_ns, stamp_ns);
    if (static_cast<int>(frame->width) != camera.width_px() ||
        static_cast<int>(frame->height) != camera.height_px())
      throw RecordingError(what + ": a " + std::to_string(frame->width) + "x" +
                           std::to_string(frame->height) + " frame, but the session's rig.yaml has a " +
                           std::to_string(camera.width_px()) + "x" + std::to_string(camera.height_px()) +
                           " camera: not the recording of this session");
    const std::optional<BodyAt> body = body_at(trajectory, stamp_ns);
    if (!body) continue;
    ++out.frames_in_span;
    const Eigen::Isometry3d T_world_cam = body->T_world_body * T_body_cam;
    std::shared_ptr<const Pixels> pixels;  // copied once, when the frame is the best yet of any anomaly
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const FrameView v = view_of(targets[i].centroid_m, targets[i].normal, T_world_cam,
                                  body->angular_rate_rad_s, camera, weights, config);
      if (!(v.weight > 0) || (out.frames[i] && out.frames[i]->view.weight >= v.weight)) continue;
      if (occlusion && occlusion->blocks(T_world_cam.translation(), targets[i].centroid_m,
                                         config.occlusion_start_margin_m, config.occlusion_end_margin_m)) {
        ++out.occluded;
        continue;
      }
      if (!pixels)
        pixels = std::make_shared<const Pixels>(Pixels{{frame->pixels.begin(), frame->pixels.end()},
                                                       static_cast<int>(frame->width),
                                                       static_cast<int>(frame->height)});
      AnomalyFrame f;
      f.stamp_ns = stamp_ns;
      f.frame_number = frame->sample->frame_number;
      f.message_index = index;
      f.T_world_cam = T_world_cam;
      f.view = v;
      out.frames[i] = f;
      chosen_pixels[i] = pixels;
    }
  }
  if (!cursor.error().empty())
    out.note = file + " ends early (" + cursor.error() + "): the frames before the cut";
  if (out.frames_read == 0) throw RecordingError(file + ": no raw/thermal frame decodes");
  if (out.frames_in_span == 0)
    throw RecordingError(file + ": its thermal frames (" + span_text(out.first_stamp_ns, out.last_stamp_ns) +
                         ") do not cover the session's trajectory (" +
                         span_text(trajectory.front().stamp_ns, trajectory.back().stamp_ns) +
                         "): not the recording this session was made from");
  // Each chosen frame converted once, however many anomalies it shows.
  std::map<const Pixels*, std::shared_ptr<const radiometry::TemperatureImage>> converted;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (!out.frames[i]) continue;
    const Pixels* p = chosen_pixels[i].get();
    auto& image = converted[p];
    if (!image)
      image = std::make_shared<const radiometry::TemperatureImage>(
          radiometry::temperature_image(p->dn, p->width, p->height, model, correction));
    out.frames[i]->image = image;
  }
  return out;
}

}  // namespace thermolio::analyze::report
