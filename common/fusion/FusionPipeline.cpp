#include "common/fusion/FusionPipeline.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "common/camera/PinholeCamera.hpp"
#include "common/fusion/FrameFusion.hpp"
#include "common/fusion/PoseTrack.hpp"
#include "common/fusion/SurfaceNormals.hpp"
#include "common/fusion/ThermalImageView.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/util/Nanoseconds.hpp"

namespace thermolio::fusion {

namespace {

using util::ns_of;

bool is_tracked(const lio::ScanResult& r) {
  return (r.state.status == lio::LioStatus::Tracking || r.state.status == lio::LioStatus::Degenerate) &&
         !r.body_track.empty() && !r.world_points_m.empty();
}

}  // namespace

// One scan while the fusion needs it: its points (for painting and the z-buffer) and, until it is handed
// out, the weighted sums of the temperatures its points received.
struct FusionPipeline::ScanEntry {
  lio::LioState state;
  std::vector<Eigen::Vector3f> points;
  std::vector<float> intensity, time_s;  // as the scan had them (may be empty)
  std::vector<int64_t> stamp_ns;         // absolute time of each point
  int64_t start_ns = 0, end_ns = 0;
  int64_t arrival_ns = 0;
  bool tracked = false;
  bool stationary = false;
  bool published = false;
  std::vector<float> weighted_sum, weight;  // per point; freed once published
};

PreparedCalibration::PreparedCalibration() = default;
PreparedCalibration::PreparedCalibration(PreparedCalibration&&) noexcept = default;
PreparedCalibration& PreparedCalibration::operator=(PreparedCalibration&&) noexcept = default;
PreparedCalibration::~PreparedCalibration() = default;

void FusionPipelineConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  fusion.validate(where);
  camera::validate(intrinsics);
  if (max_held_frames < 1) throw std::invalid_argument("fusion pipeline: max_held_frames must be >= 1");
  if (max_retained_scans < 2) throw std::invalid_argument("fusion stage: max_retained_scans must be >= 2");
  if (!T_cam_body.matrix().allFinite()) throw std::invalid_argument("rig: T_cam_body is not finite");
}

PreparedCalibration prepare_calibration(const FusionPipelineConfig& config, const FusionCalibration& c) {
  const camera::CameraIntrinsics& now = config.intrinsics;
  if (c.intrinsics.width_px != now.width_px || c.intrinsics.height_px != now.height_px) {
    throw std::invalid_argument("fusion: calibration for " + std::to_string(c.intrinsics.width_px) + " x " +
                                std::to_string(c.intrinsics.height_px) + " px, the running camera is " +
                                std::to_string(now.width_px) + " x " + std::to_string(now.height_px) + " px");
  }
  if (!c.T_cam_body.matrix().allFinite()) throw std::invalid_argument("fusion: T_cam_body is not finite");
  camera::validate(c.intrinsics);
  PreparedCalibration p;
  p.camera = std::make_unique<camera::PinholeCamera>(c.intrinsics);
  p.radiometry = std::make_unique<radiometry::RadiometricModel>(c.radiometry);
  p.frame_fusion = std::make_unique<FrameFusion>(*p.camera, *p.radiometry, c.T_cam_body, config.fusion);
  p.revision = c.revision;
  return p;
}

FusionPipeline::FusionPipeline(FusionPipelineConfig config) : config_(std::move(config)) {
  config_.validate();
  calibration_.camera = std::make_unique<camera::PinholeCamera>(config_.intrinsics);
  calibration_.radiometry = std::make_unique<radiometry::RadiometricModel>(config_.radiometry);
  calibration_.frame_fusion = std::make_unique<FrameFusion>(*calibration_.camera, *calibration_.radiometry,
                                                            config_.T_cam_body, config_.fusion);
  calibration_.revision = config_.calibration_revision;
  calibration_revision_ = config_.calibration_revision;
  track_ = std::make_unique<PoseTrack>();
  map_ = std::make_unique<ThermalVoxelMap>(config_.fusion, config_.session_id);
}

FusionPipeline::~FusionPipeline() = default;

void FusionPipeline::use_calibration(PreparedCalibration&& calibration) {
  calibration_ = std::move(calibration);
  calibration_revision_ = calibration_.revision;
  spdlog::info("fusion: fusing with calibration revision {} from now on", calibration_revision_);
}

void FusionPipeline::set_calibration(const FusionCalibration& calibration) {
  use_calibration(prepare_calibration(config_, calibration));
}

void FusionPipeline::add_frame(TimedThermalFrame&& frame, int64_t now_ns) {
  ++counters_.frames_received;
  const camera::CameraIntrinsics& k = config_.intrinsics;
  if (int64_t(frame.width_px) != k.width_px || int64_t(frame.height_px) != k.height_px ||
      frame.dn.size() != std::size_t(frame.width_px) * frame.height_px) {
    if (!bad_size_logged_) {
      spdlog::warn(
          "fusion: thermal frame {} is {} x {} px ({} values), the rig's camera is {} x {}: not fused "
          "(further "
          "ones only counted)",
          frame.frame_number, frame.width_px, frame.height_px, frame.dn.size(), k.width_px, k.height_px);
      bad_size_logged_ = true;
    }
    ++counters_.frames_bad_size;
    return;
  }
  if (!frame.stamp_mapped) {
    // A receive time, not the exposure on the LIO's clock.
    ++counters_.frames_unmatched;
    return;
  }
  last_frame_arrival_ns_ = now_ns;
  newest_frame_ns_ = std::max(newest_frame_ns_.value_or(frame.stamp_ns), frame.stamp_ns);
  Frame f;
  f.stamp_ns = frame.stamp_ns;
  f.width_px = int(frame.width_px);
  f.height_px = int(frame.height_px);
  f.dn = std::move(frame.dn);
  // Frames come in exposure order; a late one is put in its place.
  auto at = held_.end();
  while (at != held_.begin() && std::prev(at)->stamp_ns > f.stamp_ns) --at;
  held_.insert(at, std::move(f));
  if (held_.size() > config_.max_held_frames) {
    held_.pop_front();
    ++counters_.frames_dropped;
  }
}

void FusionPipeline::new_world_frame(const std::string& why) {
  track_->clear();
  retained_.clear();
  rebuild_points();
  tracked_before_ = false;
  if (session_used_) {
    const uint64_t index = ++counters_.sessions;
    const std::string id = config_.session_id + "-" + std::to_string(index);
    map_->begin_session(id);
    session_used_ = false;
    spdlog::info("fusion: new LIO world frame ({}): the map continues in session {}", why, id);
  }
}

void FusionPipeline::add_scan(lio::ScanResult&& r, int64_t now_ns) {
  ++counters_.scans_received;
  const bool tracked = is_tracked(r);
  // A new LIO world frame: the estimator re-initialised (it seeds a new map), or tracking was lost.
  if (tracked_before_ && (r.map_seeded || !tracked)) {
    new_world_frame(r.map_seeded ? "the LIO seeded a new map"
                                 : std::string("LIO ") + lio::to_string(r.state.status));
  }

  auto e = std::make_shared<ScanEntry>();
  e->state = r.state;
  e->end_ns = r.state.stamp_ns;
  e->start_ns = e->end_ns;
  e->arrival_ns = now_ns;
  e->tracked = tracked;
  e->stationary = r.state.stationary;
  const std::size_t n = r.world_points_m.size();
  const bool has_time = r.point_time_s.size() == n, has_intensity = r.intensity.size() == n;
  e->points.reserve(n);
  e->stamp_ns.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!r.world_points_m[i].allFinite()) continue;  // never painted, never in the z-buffer, not sent
    e->points.push_back(r.world_points_m[i]);
    const int64_t t = has_time ? e->end_ns + ns_of(r.point_time_s[i]) : e->end_ns;
    e->stamp_ns.push_back(t);
    e->start_ns = std::min(e->start_ns, t);
    if (has_time) e->time_s.push_back(r.point_time_s[i]);
    if (has_intensity) e->intensity.push_back(r.intensity[i]);
  }
  latest_scan_end_ns_ = std::max(latest_scan_end_ns_, e->end_ns);
  if (tracked) {
    track_->add(std::span<const lio::TimedBodyPose>(r.body_track));
    tracked_before_ = true;
    e->weighted_sum.assign(e->points.size(), 0.0f);
    e->weight.assign(e->points.size(), 0.0f);
    retained_.push_back(e);
    // Keep the scans a frame still waiting may need (its window reaches back window_s/2), and always the
    // current and the previous one for the z-buffer.
    const int64_t half = ns_of(config_.fusion.window_s / 2);
    const int64_t needed_from =
        (held_.empty() ? e->start_ns : std::min(held_.front().stamp_ns, e->start_ns)) - half;
    while (retained_.size() > config_.max_retained_scans ||
           (retained_.size() > 2 && retained_.front()->end_ns < needed_from)) {
      retained_.pop_front();
    }
    rebuild_points();
  }
  waiting_.push_back(std::move(e));
  fuse_ready_frames(false);
}

void FusionPipeline::rebuild_points() {
  points_.clear();
  point_stamp_ns_.clear();
  point_owner_.clear();
  point_index_.clear();
  owners_.clear();
  for (const auto& s : retained_) {
    const auto owner = static_cast<uint32_t>(owners_.size());
    owners_.push_back(s.get());
    points_.insert(points_.end(), s->points.begin(), s->points.end());
    point_stamp_ns_.insert(point_stamp_ns_.end(), s->stamp_ns.begin(), s->stamp_ns.end());
    for (std::size_t i = 0; i < s->points.size(); ++i) {
      point_owner_.push_back(owner);
      point_index_.push_back(static_cast<uint32_t>(i));
    }
  }
  normals_.clear();
  if (points_.empty()) return;
  // Normals face the rig (its latest position): the incidence angle only needs the line, not the side.
  const Eigen::Vector3f viewpoint = retained_.back()->state.p_world_body_m.cast<float>();
  estimate_normals(points_, config_.fusion.normal_voxel_m, viewpoint, normals_);
}

std::vector<FusedScan> FusionPipeline::poll(int64_t now_ns) {
  std::vector<FusedScan> out;
  fuse_ready_frames(false);
  complete_scans(now_ns, false, out);
  return out;
}

std::vector<FusedScan> FusionPipeline::finish(int64_t now_ns) {
  std::vector<FusedScan> out;
  fuse_ready_frames(true);
  complete_scans(now_ns, true, out);
  return out;
}

void FusionPipeline::fuse_ready_frames(bool end_of_stream) {
  const int64_t half = ns_of(config_.fusion.window_s / 2);
  while (!held_.empty()) {
    const Frame& f = held_.front();
    // Its window's points have not all arrived: a later scan will bring them.
    if (!end_of_stream && f.stamp_ns + half > latest_scan_end_ns_) break;
    Frame frame = std::move(held_.front());
    held_.pop_front();
    if (track_->empty() || points_.empty() || frame.stamp_ns < track_->first_ns() ||
        frame.stamp_ns > track_->last_ns()) {
      ++counters_.frames_unmatched;
      continue;
    }
    fuse(frame);
  }
}

void FusionPipeline::fuse(const Frame& frame) {
  const std::optional<Eigen::Isometry3d> T_world_body = track_->T_world_body(frame.stamp_ns);
  if (!T_world_body) {
    ++counters_.frames_unmatched;
    return;
  }
  const double rate = track_->omega_body_rad_s(frame.stamp_ns).value_or(Eigen::Vector3d::Zero()).norm();
  const int64_t half = ns_of(config_.fusion.window_s / 2);
  paint_.assign(points_.size(), 0);
  std::size_t candidates = 0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int64_t dt = point_stamp_ns_[i] - frame.stamp_ns;
    if (dt >= -half && dt <= half) {
      paint_[i] = 1;
      ++candidates;
    }
  }
  observations_.clear();
  if (candidates > 0) {
    ThermalImageView view;
    view.width_px = frame.width_px;
    view.height_px = frame.height_px;
    view.dn = frame.dn.data();
    view.stamp_ns = frame.stamp_ns;
    calibration_.frame_fusion->fuse(view, *T_world_body, rate, points_, normals_, paint_, observations_);
  }
  if (!observations_.empty()) {
    for (const Observation& o : observations_) {
      map_->add(points_[o.point_index], o.temperature_c, o.weight, frame.stamp_ns,
                owners_[point_owner_[o.point_index]]->stationary);
    }
    session_used_ = true;
  }
  for (const Observation& o : observations_) {
    ScanEntry& s = *owners_[point_owner_[o.point_index]];
    if (s.published) continue;  // handed out already (it waited too long): the map still has it
    const uint32_t i = point_index_[o.point_index];
    s.weighted_sum[i] += o.weight * o.temperature_c;
    s.weight[i] += o.weight;
  }
  ++counters_.frames_fused;
  counters_.observations += observations_.size();
}

void FusionPipeline::complete_scans(int64_t now_ns, bool end_of_stream, std::vector<FusedScan>& out) {
  const int64_t half = ns_of(config_.fusion.window_s / 2);
  const int64_t timeout_ns = ns_of(config_.camera_timeout_s);
  while (!waiting_.empty()) {
    ScanEntry& s = *waiting_.front();
    bool done = end_of_stream || !s.tracked;
    if (!done) {
      const int64_t needed_until = s.end_ns + half;
      // Every frame it needs was fused: a newer frame exists and none at or before its window's end is held.
      const bool frames_done = newest_frame_ns_ && *newest_frame_ns_ > needed_until &&
                               (held_.empty() || held_.front().stamp_ns > needed_until);
      // No frame will come: none ever did, or the scans ran on past the newest one (camera stopped or
      // absent).
      const bool camera_absent =
          !newest_frame_ns_ || latest_scan_end_ns_ - *newest_frame_ns_ > timeout_ns ||
          (config_.wall_clock_timeouts && now_ns - last_frame_arrival_ns_ > timeout_ns);
      const bool waited_out = config_.wall_clock_timeouts && now_ns - s.arrival_ns > timeout_ns;
      done = frames_done || camera_absent || waited_out;
    }
    if (!done) break;
    out.push_back(publish(s));
    waiting_.pop_front();
  }
}

FusedScan FusionPipeline::publish(ScanEntry& s) {
  FusedScan out;
  out.state = s.state;
  out.scan_points = s.points.size();
  std::size_t painted = 0;
  for (float w : s.weight) painted += w > 0;
  codec::ThermalCloud& c = out.cloud;
  const bool with_time = s.time_s.size() == s.points.size(),
             with_intensity = s.intensity.size() == s.points.size();
  const std::size_t n = painted > 0 ? painted : s.points.size();
  c.position_m.reserve(n);
  if (painted > 0) c.temperature_c.reserve(n);
  if (with_time) c.time_s.reserve(n);
  if (with_intensity) c.intensity.reserve(n);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (painted > 0) {
      if (!(s.weight[i] > 0)) continue;
      c.temperature_c.push_back(s.weighted_sum[i] / s.weight[i]);
    }
    c.position_m.push_back({s.points[i].x(), s.points[i].y(), s.points[i].z()});
    if (with_time) c.time_s.push_back(s.time_s[i]);
    if (with_intensity) c.intensity.push_back(s.intensity[i]);
  }
  s.published = true;
  s.weighted_sum = {};
  s.weight = {};
  ++counters_.scans_completed;
  counters_.scans_painted += painted > 0;
  counters_.points_painted += painted;
  return out;
}

}  // namespace thermolio::fusion
