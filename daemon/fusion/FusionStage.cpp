#include "daemon/fusion/FusionStage.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common/camera/PinholeCamera.hpp"
#include "common/fusion/FrameFusion.hpp"
#include "common/fusion/PoseTrack.hpp"
#include "common/fusion/SurfaceNormals.hpp"
#include "common/fusion/ThermalImageView.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/util/Time.hpp"

namespace thermolio::daemon {

namespace {

constexpr int64_t kNsPerS = 1'000'000'000;

int64_t ns_of(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e9)); }

bool is_tracked(const lio::ScanResult& r) {
  return (r.state.status == lio::LioStatus::Tracking || r.state.status == lio::LioStatus::Degenerate) &&
         !r.body_track.empty() && !r.world_points_m.empty();
}

}  // namespace

// One scan while the fusion needs it: its points (for painting and the z-buffer) and, until it is handed
// out, the weighted sums of the temperatures its points received.
struct FusionStage::ScanEntry {
  lio::LioState state;
  std::vector<Eigen::Vector3f> points;
  std::vector<float> intensity, time_s;  // as the scan had them (may be empty)
  std::vector<int64_t> stamp_ns;         // absolute time of each point
  int64_t start_ns = 0, end_ns = 0;
  int64_t arrival_mono_ns = 0;
  bool tracked = false;
  bool stationary = false;
  bool published = false;
  std::vector<float> weighted_sum, weight;  // per point; freed once published
};

// A calibration built on the caller's thread, taken by the fusion thread before its next frame.
struct FusionStage::PendingCalibration {
  std::unique_ptr<camera::PinholeCamera> camera;
  std::unique_ptr<radiometry::RadiometricModel> radiometry;
  std::unique_ptr<fusion::FrameFusion> frame_fusion;
  int64_t revision = 0;
};

void FusionStageConfig::validate() const {
  fusion.validate();
  camera::validate(intrinsics);
  if (frame_queue_capacity < 4) throw std::invalid_argument("fusion.frame_queue_capacity: below 4");
  if (scan_queue_capacity < 2) throw std::invalid_argument("fusion.scan_queue_capacity: below 2");
  if (!(camera_timeout_s > 0) || !std::isfinite(camera_timeout_s)) {
    throw std::invalid_argument("fusion.camera_timeout_s must be > 0");
  }
  if (max_retained_scans < 2) throw std::invalid_argument("fusion stage: max_retained_scans must be >= 2");
  if (!T_cam_body.matrix().allFinite()) throw std::invalid_argument("rig: T_cam_body is not finite");
}

FusionStage::FusionStage(FusionStageConfig config, CloudCallback on_cloud)
    : config_(std::move(config)),
      on_cloud_(std::move(on_cloud)),
      frames_("fusion/frames", config_.frame_queue_capacity),
      scans_("fusion/scans", config_.scan_queue_capacity) {
  config_.validate();
  camera_ = std::make_unique<camera::PinholeCamera>(config_.intrinsics);
  radiometry_ = std::make_unique<radiometry::RadiometricModel>(config_.radiometry);
  frame_fusion_ =
      std::make_unique<fusion::FrameFusion>(*camera_, *radiometry_, config_.T_cam_body, config_.fusion);
  track_ = std::make_unique<fusion::PoseTrack>();
  map_ = std::make_unique<fusion::ThermalVoxelMap>(config_.fusion, config_.session_id);
  calibration_revision_ = config_.calibration_revision;
  thread_ = std::thread([this] { run(); });
}

FusionStage::~FusionStage() { stop(); }

void FusionStage::stop() {
  stop_ = true;
  frames_.close();
  scans_.close();
  if (thread_.joinable()) thread_.join();
}

void FusionStage::push_frame(drivers::ThermalFrame&& frame) {
  ++pending_;
  if (!frames_.push(std::move(frame))) --pending_;  // the oldest was dropped (counted by the queue)
}

void FusionStage::push_scan(lio::ScanResult&& scan) {
  ++pending_;
  if (!scans_.push(std::move(scan))) --pending_;
}

bool FusionStage::drain(double timeout_s, bool end_of_stream) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::unique_lock lock(mutex_);
  const uint64_t generation = flush_generation_;
  if (end_of_stream) flush_requested_ = true;
  while (true) {
    if (pending_ == 0 && (!end_of_stream || flush_generation_ != generation)) return true;
    if (stop_ || std::chrono::steady_clock::now() >= deadline) return false;
    idle_cv_.wait_for(lock, std::chrono::milliseconds(5));
  }
}

bool FusionStage::backlogged() const {
  const status::QueueStatus f = frames_.health(), s = scans_.health();
  if (std::size_t(f.depth) * 2 > f.capacity || std::size_t(s.depth) * 2 > s.capacity) return true;
  // Frames held for scans that have not come yet: wait while scans still arrive (they will release the
  // frames); once none came for a second (LIO stopped, no LiDAR in the file) waiting would not help.
  std::lock_guard lock(mutex_);
  const bool scans_flowing = last_scan_mono_ns_ > 0 && util::monotonic_ns() - last_scan_mono_ns_ < kNsPerS;
  return scans_flowing && held_count_ * 2 > config_.frame_queue_capacity;
}

std::vector<status::QueueStatus> FusionStage::queue_health() const {
  status::QueueStatus f = frames_.health();
  const status::QueueStatus s = scans_.health();
  std::lock_guard lock(mutex_);
  // The frames held waiting for their scans are part of the same buffer, as seen from outside.
  f.depth += static_cast<uint32_t>(held_count_);
  f.capacity += static_cast<uint32_t>(config_.frame_queue_capacity);
  f.dropped += counters_.frames_dropped;
  return {f, s};
}

FusionStageCounters FusionStage::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

void FusionStage::with_map(const std::function<void(fusion::ThermalVoxelMap&)>& fn) {
  std::lock_guard lock(map_mutex_);
  fn(*map_);
}

void FusionStage::read_map(const std::function<void(const fusion::ThermalVoxelMap&)>& fn) const {
  std::lock_guard lock(map_mutex_);
  fn(*map_);
}

void FusionStage::set_calibration(const FusionCalibration& c) {
  const camera::CameraIntrinsics& now = config_.intrinsics;  // never changes after construction
  if (c.intrinsics.width_px != now.width_px || c.intrinsics.height_px != now.height_px) {
    throw std::invalid_argument("fusion: calibration for " + std::to_string(c.intrinsics.width_px) + " x " +
                                std::to_string(c.intrinsics.height_px) + " px, the running camera is " +
                                std::to_string(now.width_px) + " x " + std::to_string(now.height_px) + " px");
  }
  if (!c.T_cam_body.matrix().allFinite()) throw std::invalid_argument("fusion: T_cam_body is not finite");
  camera::validate(c.intrinsics);
  auto next = std::make_unique<PendingCalibration>();
  next->camera = std::make_unique<camera::PinholeCamera>(c.intrinsics);
  next->radiometry = std::make_unique<radiometry::RadiometricModel>(c.radiometry);
  next->frame_fusion = std::make_unique<fusion::FrameFusion>(*next->camera, *next->radiometry, c.T_cam_body,
                                                             config_.fusion);
  next->revision = c.revision;
  std::lock_guard lock(mutex_);
  pending_calibration_ = std::move(next);
}

int64_t FusionStage::calibration_revision() const {
  std::lock_guard lock(mutex_);
  return calibration_revision_;
}

void FusionStage::take_new_calibration() {
  std::unique_ptr<PendingCalibration> next;
  {
    std::lock_guard lock(mutex_);
    next = std::move(pending_calibration_);
  }
  if (!next) return;
  frame_fusion_ = std::move(next->frame_fusion);
  camera_ = std::move(next->camera);
  radiometry_ = std::move(next->radiometry);
  {
    std::lock_guard lock(mutex_);
    calibration_revision_ = next->revision;
  }
  spdlog::info("fusion: fusing with calibration revision {} from now on", next->revision);
}

void FusionStage::run() {
  while (!stop_) {
    take_new_calibration();
    bool flush = false;
    {
      std::lock_guard lock(mutex_);
      flush = flush_requested_;
    }
    uint64_t handled = 0;
    try {
      // One scan at a time, and before it every frame queued so far: a frame is always queued before the scan
      // that needs it (the LIO emits a scan only after data later than its frames), so the scan finds its
      // frames held, whatever the threads' timing (a replay gives the same result on any machine).
      std::optional<lio::ScanResult> scan = scans_.try_pop();
      while (handled < 4096) {
        std::optional<drivers::ThermalFrame> frame = frames_.try_pop();
        if (!frame) break;
        ++handled;
        handle_frame(std::move(*frame), util::monotonic_ns());
      }
      if (scan) {
        ++handled;
        handle_scan(std::move(*scan), util::monotonic_ns());
      } else if (handled == 0) {
        if (std::optional<drivers::ThermalFrame> frame = frames_.pop(std::chrono::milliseconds(flush ? 1 : 10))) {
          ++handled;
          handle_frame(std::move(*frame), util::monotonic_ns());
        }
      }
      fuse_ready_frames(false);
      complete_scans(util::monotonic_ns(), false);
      if (flush && frames_.empty() && scans_.empty()) {
        fuse_ready_frames(true);
        complete_scans(util::monotonic_ns(), true);
        std::lock_guard lock(mutex_);
        flush_requested_ = false;
        ++flush_generation_;
      }
    } catch (const std::exception& e) {
      // A model refused something it should have handled: log, drop the state that may be inconsistent and go
      // on with the next data rather than stop fusing for good.
      if (!error_logged_) spdlog::error("fusion: {} (further errors are only counted)", e.what());
      error_logged_ = true;
      std::lock_guard lock(mutex_);
      ++counters_.callback_errors;
    }
    {
      std::lock_guard lock(mutex_);
      pending_ -= handled;
      held_count_ = held_.size();
    }
    idle_cv_.notify_all();
  }
}

void FusionStage::handle_frame(drivers::ThermalFrame&& frame, int64_t now_mono_ns) {
  {
    std::lock_guard lock(mutex_);
    ++counters_.frames_received;
  }
  const camera::CameraIntrinsics& k = config_.intrinsics;
  if (int64_t(frame.width) != k.width_px || int64_t(frame.height) != k.height_px ||
      frame.pixels.size() != std::size_t(frame.width) * frame.height) {
    if (!bad_size_logged_) {
      spdlog::warn(
          "fusion: thermal frame {} is {} x {} px ({} values), the rig's camera is {} x {}: not fused "
          "(further "
          "ones only counted)",
          frame.frame_number, frame.width, frame.height, frame.pixels.size(), k.width_px, k.height_px);
      bad_size_logged_ = true;
    }
    std::lock_guard lock(mutex_);
    ++counters_.frames_bad_size;
    return;
  }
  if (!frame.host_stamp_mapped) {
    // A receive time, not the exposure on the LIO's clock (the camera's clock sync is not locked yet).
    std::lock_guard lock(mutex_);
    ++counters_.frames_unmatched;
    return;
  }
  last_frame_mono_ns_ = now_mono_ns;
  newest_frame_ns_ = std::max(newest_frame_ns_.value_or(frame.host_stamp_ns), frame.host_stamp_ns);
  Frame f;
  f.stamp_ns = frame.host_stamp_ns;
  f.width_px = int(frame.width);
  f.height_px = int(frame.height);
  f.dn = std::move(frame.pixels);
  // Frames come in exposure order; a late one is put in its place.
  auto at = held_.end();
  while (at != held_.begin() && std::prev(at)->stamp_ns > f.stamp_ns) --at;
  held_.insert(at, std::move(f));
  if (held_.size() > config_.frame_queue_capacity) {
    held_.pop_front();
    std::lock_guard lock(mutex_);
    ++counters_.frames_dropped;
  }
}

void FusionStage::new_world_frame(const std::string& why) {
  track_->clear();
  retained_.clear();
  rebuild_points();
  tracked_before_ = false;
  if (session_used_) {
    uint64_t index;
    {
      std::lock_guard lock(mutex_);
      index = ++counters_.sessions;
    }
    const std::string id = config_.session_id + "-" + std::to_string(index);
    {
      std::lock_guard lock(map_mutex_);
      map_->begin_session(id);
    }
    session_used_ = false;
    spdlog::info("fusion: new LIO world frame ({}): the map continues in session {}", why, id);
  }
}

void FusionStage::handle_scan(lio::ScanResult&& r, int64_t now_mono_ns) {
  {
    std::lock_guard lock(mutex_);
    ++counters_.scans_received;
    last_scan_mono_ns_ = now_mono_ns;
  }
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
  e->arrival_mono_ns = now_mono_ns;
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

void FusionStage::rebuild_points() {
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
  fusion::estimate_normals(points_, config_.fusion.normal_voxel_m, viewpoint, normals_);
}

void FusionStage::fuse_ready_frames(bool end_of_stream) {
  const int64_t half = ns_of(config_.fusion.window_s / 2);
  while (!held_.empty()) {
    const Frame& f = held_.front();
    // Its window's points have not all arrived: a later scan will bring them.
    if (!end_of_stream && f.stamp_ns + half > latest_scan_end_ns_) break;
    Frame frame = std::move(held_.front());
    held_.pop_front();
    if (track_->empty() || points_.empty() || frame.stamp_ns < track_->first_ns() ||
        frame.stamp_ns > track_->last_ns()) {
      std::lock_guard lock(mutex_);
      ++counters_.frames_unmatched;
      continue;
    }
    fuse(frame);
  }
}

void FusionStage::fuse(const Frame& frame) {
  const std::optional<Eigen::Isometry3d> T_world_body = track_->T_world_body(frame.stamp_ns);
  if (!T_world_body) {
    std::lock_guard lock(mutex_);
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
    fusion::ThermalImageView view;
    view.width_px = frame.width_px;
    view.height_px = frame.height_px;
    view.dn = frame.dn.data();
    view.stamp_ns = frame.stamp_ns;
    frame_fusion_->fuse(view, *T_world_body, rate, points_, normals_, paint_, observations_);
  }
  if (!observations_.empty()) {
    std::lock_guard lock(map_mutex_);
    for (const fusion::Observation& o : observations_) {
      map_->add(points_[o.point_index], o.temperature_c, o.weight, frame.stamp_ns,
                owners_[point_owner_[o.point_index]]->stationary);
    }
    session_used_ = true;
  }
  for (const fusion::Observation& o : observations_) {
    ScanEntry& s = *owners_[point_owner_[o.point_index]];
    if (s.published) continue;  // handed out already (it waited too long): the map still has it
    const uint32_t i = point_index_[o.point_index];
    s.weighted_sum[i] += o.weight * o.temperature_c;
    s.weight[i] += o.weight;
  }
  std::lock_guard lock(mutex_);
  ++counters_.frames_fused;
  counters_.observations += observations_.size();
}

void FusionStage::complete_scans(int64_t now_mono_ns, bool end_of_stream) {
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
          (config_.wall_clock_timeouts && now_mono_ns - last_frame_mono_ns_ > timeout_ns);
      const bool waited_out = config_.wall_clock_timeouts && now_mono_ns - s.arrival_mono_ns > timeout_ns;
      done = frames_done || camera_absent || waited_out;
    }
    if (!done) break;
    publish(s);
    waiting_.pop_front();
  }
}

void FusionStage::publish(ScanEntry& s) {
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
  {
    std::lock_guard lock(mutex_);
    ++counters_.scans_completed;
    counters_.scans_painted += painted > 0;
    counters_.points_painted += painted;
  }
  if (!on_cloud_) return;
  try {
    on_cloud_(std::move(out));
  } catch (const std::exception& e) {
    uint64_t n_errors;
    {
      std::lock_guard lock(mutex_);
      n_errors = counters_.callback_errors++;
    }
    if (n_errors == 0) spdlog::warn("fusion: cloud consumer: {} (further errors only counted)", e.what());
  }
}

}  // namespace thermolio::daemon
