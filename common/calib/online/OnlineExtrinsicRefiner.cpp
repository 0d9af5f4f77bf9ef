#include "common/calib/online/OnlineExtrinsicRefiner.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "common/calib/extrinsic/ExtrinsicFigures.hpp"
#include "common/calib/extrinsic/ExtrinsicView.hpp"
#include "common/calib/lidar_edges/LidarEdgeExtractor.hpp"
#include "common/util/Angles.hpp"
#include "common/util/Nanoseconds.hpp"

namespace thermolio::calib {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Every k-th edge point so that at most `max_points` remain, spread over all lines.
void thin(LidarEdges& edges, std::size_t max_points) {
  if (edges.points.size() <= max_points) return;
  const double stride = double(edges.points.size()) / double(max_points);
  std::vector<LidarEdgePoint> kept;
  kept.reserve(max_points);
  for (std::size_t i = 0; i < max_points; ++i) kept.push_back(edges.points[std::size_t(double(i) * stride)]);
  edges.points = std::move(kept);
}

}  // namespace

struct OnlineExtrinsicRefiner::View {
  int64_t stamp_ns = 0;
  LidarEdges lidar;
  ThermalEdges thermal;
};

OnlineExtrinsicRefiner::OnlineExtrinsicRefiner(OnlineRefinementConfig config,
                                               camera::CameraIntrinsics intrinsics,
                                               const Eigen::Isometry3d& T_lidar_body,
                                               const Eigen::Isometry3d& T_cam_lidar)
    : config_(std::move(config)),
      intrinsics_(std::move(intrinsics)),
      T_lidar_body_(T_lidar_body),
      T_cam_lidar_(T_cam_lidar),
      cloud_(config_.cloud_window_s + config_.keyframe_interval_s + 1.0),
      decision_(config_) {
  config_.validate();
  // A running rig is near its calibration: a narrow coarse search, and the online keys for what views on the
  // move need (see OnlineRefinementConfig).
  solver_config_ = config_.solver;
  solver_config_.coarse_search = config_.coarse_search_range_deg > 0;
  solver_config_.coarse_rotation_range_deg = config_.coarse_search_range_deg;
  solver_config_.coarse_rotation_step_deg = std::max(config_.coarse_search_range_deg / 10.0, 0.05);
  solver_config_.min_match_fraction = config_.min_match_fraction;
  solver_config_.match_radius_px = config_.match_radius_px;
  solver_config_.prior_translation_sigma_m = config_.prior_translation_sigma_m;
  solver_config_.max_correction_deg = config_.max_correction_deg;
  solver_config_.max_correction_m = config_.max_correction_m;
  if (!T_lidar_body.matrix().allFinite() || !T_cam_lidar.matrix().allFinite()) {
    throw std::invalid_argument("online extrinsic refinement: T_lidar_body and T_cam_lidar must be finite");
  }
}

OnlineExtrinsicRefiner::~OnlineExtrinsicRefiner() = default;

void OnlineExtrinsicRefiner::add_scan(const lio::ScanResult& scan) {
  if (!cloud_.add_scan(scan)) {
    // The world frame changed: held frames can no longer be placed, and the last view's pose means nothing.
    status_.frames_uncovered += held_.size();
    held_.clear();
    last_view_pose_.reset();
  }
}

bool OnlineExtrinsicRefiner::wants_frame(int64_t stamp_ns) const {
  return stamp_ns >= next_frame_ns_ && held_.size() < 8;
}

void OnlineExtrinsicRefiner::add_frame(int64_t stamp_ns, cv::Mat1f temperature_c) {
  if (temperature_c.cols != intrinsics_.width_px || temperature_c.rows != intrinsics_.height_px) {
    throw std::invalid_argument(
        fmt::format("online extrinsic refinement: a {} x {} px frame, the camera's is {} x {}",
                    temperature_c.cols, temperature_c.rows, intrinsics_.width_px, intrinsics_.height_px));
  }
  if (!wants_frame(stamp_ns)) return;
  next_frame_ns_ = stamp_ns + util::ns_of(config_.keyframe_interval_s);
  held_.push_back({stamp_ns, std::move(temperature_c)});
  ++status_.frames_taken;
}

std::optional<RefinementProposal> OnlineExtrinsicRefiner::step() {
  std::optional<RefinementProposal> proposal;
  const double half = config_.cloud_window_s / 2;
  while (!held_.empty()) {
    const HeldFrame& f = held_.front();
    if (!cloud_.covers(f.stamp_ns, half)) {
      // Scans still to come cover it; older than the window's reach they never will.
      if (cloud_.newest_end_ns() < f.stamp_ns + util::ns_of(half) && cloud_.scans() > 0) break;
      if (cloud_.scans() == 0) break;
      ++status_.frames_uncovered;
      held_.pop_front();
      continue;
    }
    HeldFrame frame = std::move(held_.front());
    held_.pop_front();
    if (!cloud_.well_constrained(frame.stamp_ns, half)) {
      ++status_.frames_degenerate;
      continue;
    }
    if (build_view(frame)) {
      if (auto p = solve()) proposal = std::move(p);
    }
  }
  return proposal;
}

bool OnlineExtrinsicRefiner::build_view(const HeldFrame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::optional<Eigen::Isometry3d> T_world_body = cloud_.T_world_body(frame.stamp_ns);
  if (!T_world_body) {
    ++status_.frames_uncovered;
    return false;
  }
  if (last_view_pose_) {
    const Eigen::Isometry3d d = last_view_pose_->inverse() * *T_world_body;
    const double moved_m = d.translation().norm();
    const double turned_deg = Eigen::AngleAxisd(d.linear()).angle() * util::kDegPerRad;
    if (moved_m < config_.min_keyframe_motion_m && turned_deg < config_.min_keyframe_rotation_deg) {
      ++status_.frames_still;
      return false;
    }
  }
  auto view = std::make_unique<View>();
  view->stamp_ns = frame.stamp_ns;
  const Eigen::Isometry3d T_lidar_world = T_lidar_body_ * T_world_body->inverse();
  const std::vector<Eigen::Vector3f> points =
      cloud_.points_in(T_lidar_world, frame.stamp_ns, config_.cloud_window_s / 2);
  view->lidar = extract_lidar_edges(points, config_.lidar_edges);
  ++status_.views_built;
  status_.last_view_ns = frame.stamp_ns;
  last_view_pose_ = *T_world_body;
  std::string verdict = lidar_edges_verdict(view->lidar);
  if (verdict.empty() || !config_.figures_directory.empty()) {
    view->thermal = detect_thermal_edges(frame.temperature_c, config_.thermal_edges);
    if (verdict.empty() && view->thermal.pixels.empty()) verdict = "no thermal edges in the frame";
  }
  if (!config_.figures_directory.empty()) {
    ExtrinsicFigureInput input;
    input.temperature_c = &frame.temperature_c;
    input.thermal_edges = view->thermal.pixels.empty() ? nullptr : &view->thermal;
    input.cloud_lidar_m = points;
    input.lidar_edges = &view->lidar;
    input.intrinsics = intrinsics_;
    input.T_cam_lidar = T_cam_lidar_;
    write_extrinsic_figures(input, config_.figures_directory, fmt::format("view-{}", status_.views_built));
  }
  status_.last_view_ms = ms_since(t0);
  status_.last_view_verdict = verdict;
  if (!verdict.empty()) {
    ++status_.views_without_edges;
    return false;
  }
  thin(view->lidar, config_.max_edge_points_per_view);
  views_.push_back(std::move(view));
  while (views_.size() > config_.window_views) views_.pop_front();
  status_.views_in_window = views_.size();
  return true;
}

std::optional<RefinementProposal> OnlineExtrinsicRefiner::solve() {
  if (views_.size() < config_.min_views) return std::nullopt;
  const auto t0 = std::chrono::steady_clock::now();
  ExtrinsicSolution s;
  // A view the others disagree with (built where the LIO drifted, or of edges that have no thermal twin
  // nearby but a wrong one) spoils the solve of all: while the fit is poor, the view with the largest RMS
  // residual of its own goes, and the rest are solved again.
  for (;;) {
    std::vector<ExtrinsicView> views;
    views.reserve(views_.size());
    for (const auto& v : views_) views.push_back({&v->lidar, &v->thermal});
    s = solve_extrinsic(std::span<const ExtrinsicView>(views), intrinsics_, T_cam_lidar_, solver_config_);
    ++status_.solves;
    if (s.converged && s.rms_residual_px > config_.max_rms_residual_px) {
      s.converged = false;
      s.verdict = fmt::format("poor fit: RMS residual {:.2f} px over {} matches (at most {} px online)",
                              s.rms_residual_px, s.matches, config_.max_rms_residual_px);
    }
    const bool poor = !s.converged && s.verdict.rfind("poor fit", 0) == 0;
    if (!poor || views_.size() <= config_.min_views || s.final_matches.empty()) break;
    std::vector<double> sum(views_.size(), 0.0);
    std::vector<std::size_t> count(views_.size(), 0);
    for (const EdgeMatch& m : s.final_matches) {
      if (m.view >= views_.size()) continue;
      sum[m.view] += m.distance_px * m.distance_px;
      ++count[m.view];
    }
    // The worst view: the largest RMS, a view without a single match counting as the worst of all.
    std::size_t worst = 0;
    double worst_rms = -1;
    for (std::size_t i = 0; i < views_.size(); ++i) {
      const double rms = count[i] ? std::sqrt(sum[i] / double(count[i])) : 1e9;
      if (rms > worst_rms) {
        worst_rms = rms;
        worst = i;
      }
    }
    views_.erase(views_.begin() + std::ptrdiff_t(worst));
    ++status_.views_evicted;
  }
  status_.views_in_window = views_.size();
  status_.last_solve_ms = ms_since(t0);
  status_.last_solve_verdict = s.verdict;
  if (!s.converged) {
    decision_.reset();
    status_.last_decision = "no decision: the solve was refused";
    return std::nullopt;
  }
  ++status_.solves_converged;
  status_.last_correction = test_correction(s, T_cam_lidar_, config_);
  if (!decision_.feed(s, T_cam_lidar_, status_.last_decision)) return std::nullopt;
  RefinementProposal p;
  p.T_cam_lidar = s.T_cam_lidar;
  p.correction = status_.last_correction;
  p.views = views_.size();
  p.first_view_ns = views_.front()->stamp_ns;
  p.last_view_ns = views_.back()->stamp_ns;
  p.summary = fmt::format(
      "online refinement from {} views over {:.1f} s: correction {:.3f} deg / {:.1f} mm ({:.1f} sigma), {} "
      "matches, RMS {:.2f} px, direction spread {:.2f}",
      p.views, double(p.last_view_ns - p.first_view_ns) * 1e-9, p.correction.correction.rotation_deg,
      p.correction.correction.translation_m * 1e3, p.correction.max_sigmas, s.matches, s.rms_residual_px,
      s.direction_spread);
  p.solution = std::move(s);
  ++status_.proposals;
  return p;
}

void OnlineExtrinsicRefiner::set_in_force(const camera::CameraIntrinsics& intrinsics,
                                          const Eigen::Isometry3d& T_cam_lidar) {
  if (intrinsics.width_px != intrinsics_.width_px || intrinsics.height_px != intrinsics_.height_px) {
    throw std::invalid_argument(
        "online extrinsic refinement: the new rig's image size differs from the running one");
  }
  intrinsics_ = intrinsics;
  T_cam_lidar_ = T_cam_lidar;
  decision_.reset();
}

}  // namespace thermolio::calib
