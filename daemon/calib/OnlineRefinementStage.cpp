#include "daemon/calib/OnlineRefinementStage.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>

#include "common/radiometry/RadiometricModel.hpp"
#include "common/radiometry/TemperatureImage.hpp"
#include "common/util/ThreadPriority.hpp"

namespace thermolio::daemon {
namespace {

std::shared_ptr<const radiometry::RadiometricModel> model_of(const rig::RigCalibration& rig) {
  try {
    return std::make_shared<const radiometry::RadiometricModel>(rig.camera.radiometry);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("calibration.online: the rig's camera.radiometry: ") + e.what());
  }
}

nlohmann::json axes(const Eigen::Vector3d& v, double scale) {
  return nlohmann::json::array({v.x() * scale, v.y() * scale, v.z() * scale});
}

}  // namespace

OnlineRefinementStage::OnlineRefinementStage(OnlineRefinementStageConfig config,
                                             const rig::RigCalibration& rig,
                                             const Eigen::Isometry3d& T_lidar_body,
                                             ProposalCallback on_proposal)
    : config_(std::move(config)),
      on_proposal_(std::move(on_proposal)),
      scans_("calibration/scans", config_.scan_queue_capacity),
      frames_("calibration/frames", 4),
      worker_("calib-online", std::chrono::milliseconds(20)) {
  config_.validate();
  refiner_ = std::make_unique<calib::OnlineExtrinsicRefiner>(config_.refinement, rig.camera.intrinsics,
                                                             T_lidar_body, rig.T_cam_lidar);
  radiometry_ = model_of(rig);
  revision_ = rig.calibration.revision;
  status_ = nlohmann::json::object();
  StageWorker::Hooks hooks;
  hooks.take_requests = [this] {
    if (!niced_) {
      niced_ = true;
      if (!util::lower_this_thread_priority(config_.thread_nice))
        spdlog::warn("calibration.online: could not lower the thread's priority");
    }
    std::optional<rig::RigCalibration> next;
    {
      std::lock_guard lock(mutex_);
      next.swap(pending_rig_);
    }
    if (next) {
      radiometry_ = model_of(*next);
      refiner_->set_in_force(next->camera.intrinsics, next->T_cam_lidar);
      revision_ = next->calibration.revision;
    }
  };
  hooks.pass = [this](std::chrono::milliseconds wait, uint64_t& handled) { pass(wait, handled); };
  hooks.queues_empty = [this] { return frames_.empty() && scans_.empty(); };
  hooks.end_of_stream = [] {};
  hooks.on_error = [this](const std::exception& e) {
    if (!error_logged_) spdlog::error("calibration.online: {} (further errors are only counted)", e.what());
    error_logged_ = true;
    ++errors_;
  };
  hooks.after_pass = [this] {
    const calib::OnlineRefinementStatus& s = refiner_->status();
    nlohmann::json j;
    j["mode"] = config_.mode == OnlineRefinementMode::kApply ? "apply" : "propose";
    j["frames_taken"] = s.frames_taken;
    j["frames_uncovered"] = s.frames_uncovered;
    j["frames_still"] = s.frames_still;
    j["frames_degenerate"] = s.frames_degenerate;
    j["views_built"] = s.views_built;
    j["views_without_edges"] = s.views_without_edges;
    j["views_evicted"] = s.views_evicted;
    j["views_in_window"] = s.views_in_window;
    j["solves"] = s.solves;
    j["solves_converged"] = s.solves_converged;
    j["proposals"] = s.proposals;
    j["last_view_verdict"] = s.last_view_verdict;
    j["last_solve_verdict"] = s.last_solve_verdict;
    j["last_decision"] = s.last_decision;
    j["last_view_ms"] = s.last_view_ms;
    j["last_solve_ms"] = s.last_solve_ms;
    j["last_view_stamp_ns"] = s.last_view_ns;
    if (s.solves_converged > 0) {
      const calib::CorrectionTest& c = s.last_correction;
      j["last_correction"] = {{"rotation_deg", c.correction.rotation_deg},
                              {"translation_m", c.correction.translation_m},
                              {"rotation_axis_deg", axes(c.correction.rotation_axis_deg, 1.0)},
                              {"translation_axis_m", axes(c.correction.translation_axis_m, 1.0)},
                              {"rotation_sigma_deg", axes(c.rotation_sigma_deg, 1.0)},
                              {"translation_sigma_m", axes(c.translation_sigma_m, 1.0)},
                              {"max_sigmas", c.max_sigmas},
                              {"significant", c.significant}};
    }
    j["errors"] = errors_;
    j["in_force_revision"] = revision_;
    std::lock_guard lock(mutex_);
    status_ = std::move(j);
  };
  hooks.close_queues = [this] {
    frames_.close();
    scans_.close();
  };
  worker_.start(std::move(hooks));
}

OnlineRefinementStage::~OnlineRefinementStage() { stop(); }

void OnlineRefinementStage::stop() { worker_.stop(); }

void OnlineRefinementStage::push_scan(const lio::ScanResult& scan) {
  lio::ScanResult copy;
  copy.state = scan.state;
  copy.map_seeded = scan.map_seeded;
  if (!scan.body_track.empty()) {
    copy.world_points_m = scan.world_points_m;
    copy.body_track = scan.body_track;
  }
  worker_.push(scans_, std::move(copy));
}

void OnlineRefinementStage::push_frame(const drivers::ThermalFrame& frame) {
  if (!frame.host_stamp_mapped || frame.host_stamp_ns < next_frame_ns_.load()) return;
  // Frames come at 50 Hz: only the one the refiner will take is copied.
  next_frame_ns_ = frame.host_stamp_ns + static_cast<int64_t>(config_.refinement.keyframe_interval_s * 1e9);
  drivers::ThermalFrame copy = frame;
  worker_.push(frames_, std::move(copy));
}

void OnlineRefinementStage::set_in_force(const rig::RigCalibration& rig) {
  std::lock_guard lock(mutex_);
  pending_rig_ = rig;
}

void OnlineRefinementStage::take_frame(drivers::ThermalFrame&& frame) {
  if (!refiner_->wants_frame(frame.host_stamp_ns)) return;
  const radiometry::TemperatureImage t =
      radiometry::temperature_image(frame.pixels, int(frame.width), int(frame.height), *radiometry_, {});
  cv::Mat1f image(t.height_px, t.width_px);
  for (int v = 0; v < t.height_px; ++v) {
    for (int u = 0; u < t.width_px; ++u) {
      const float c = t.temperature_c[std::size_t(v) * std::size_t(t.width_px) + std::size_t(u)];
      image(v, u) = std::isfinite(c) ? c : std::numeric_limits<float>::quiet_NaN();
    }
  }
  refiner_->add_frame(frame.host_stamp_ns, std::move(image));
}

void OnlineRefinementStage::pass(std::chrono::milliseconds wait, uint64_t& handled) {
  // Every frame queued so far before the scan (a frame is queued before the scans that cover it).
  std::optional<lio::ScanResult> scan = scans_.try_pop();
  while (std::optional<drivers::ThermalFrame> frame = frames_.try_pop()) {
    ++handled;
    take_frame(std::move(*frame));
  }
  if (!scan) {
    if (handled == 0) {
      if (std::optional<drivers::ThermalFrame> frame = frames_.pop(wait)) {
        ++handled;
        take_frame(std::move(*frame));
      }
    }
    return;
  }
  ++handled;
  refiner_->add_scan(*scan);
  if (std::optional<calib::RefinementProposal> p = refiner_->step()) {
    spdlog::info("calibration.online: {}", p->summary);
    if (on_proposal_) on_proposal_(*p, revision_);
  }
}

bool OnlineRefinementStage::drain(double timeout_s, bool end_of_stream) {
  return worker_.drain(timeout_s, end_of_stream);
}

bool OnlineRefinementStage::backlogged() const { return scans_.health().more_than_half_full(); }

status::QueueStatus OnlineRefinementStage::queue_health() const { return scans_.health(); }

nlohmann::json OnlineRefinementStage::status_json() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace thermolio::daemon
