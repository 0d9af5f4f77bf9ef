#pragma once
// Online refinement of T_cam_lidar from the running data (issue 14 §5): the offline targetless solver
// (paper §3.3, common/calib/extrinsic) fed with views gathered on the move instead of from one still
// position. Single-threaded, no clock: the daemon's stage (daemon/calib/OnlineRefinementStage) is the thread
// around it and a test drives it deterministically.
//   - add_scan: the LIO's tracked scans go into a LioCloudWindow (world points, body poses);
//   - wants_frame / add_frame: at most one thermal frame (in degC) every keyframe_interval_s is held until
//     the scans cover +-cloud_window_s/2 about its exposure;
//   - step: each held frame the cloud covers becomes a view - the window's points moved into the LiDAR frame
//     at the exposure (T_lidar_body * T_world_body(t)^-1) give the depth-continuous LiDAR edges, the frame
//     gives the thermal edges - unless the rig has not moved since the last view. Each new view starts a
//     multi-view solve (solve_extrinsic with the online overrides: narrow match radii, the translation held
//     by a tight prior, corrections up to max_correction_*) over the newest window_views from the rig in
//     force; while the fit is poor the view with the largest residual of its own is dropped and the rest
//     solved again; a converged solve within max_rms_residual_px goes to the RefinementDecision, which
//     proposes a new T_cam_lidar only for a significant, confirmed correction. Frames whose window holds a
//     degenerate LIO scan make no view.
// The views do not depend on T_cam_lidar (only on the LIO's poses and T_lidar_body), so they stay valid when
// a proposal is put in force (set_in_force); the next solves start from it.
#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "common/calib/extrinsic/ExtrinsicSolver.hpp"
#include "common/calib/extrinsic/ThermalEdges.hpp"
#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/calib/online/LioCloudWindow.hpp"
#include "common/calib/online/OnlineRefinementConfig.hpp"
#include "common/calib/online/RefinementDecision.hpp"
#include "common/camera/CameraIntrinsics.hpp"
#include "common/lio/LioState.hpp"

namespace thermolio::calib {

struct OnlineRefinementStatus {
  uint64_t frames_taken = 0;  // held as keyframe candidates
  uint64_t frames_uncovered =
      0;                      // dropped: the LIO lost track or re-initialised before the cloud covered them
  uint64_t frames_still = 0;  // dropped: the rig had not moved since the last view
  uint64_t frames_degenerate = 0;  // dropped: the LIO was degenerate within the view's window
  uint64_t views_built = 0;
  uint64_t views_without_edges = 0;  // no usable LiDAR or thermal edges (the verdict in last_view_verdict)
  uint64_t views_evicted = 0;  // dropped from the window: the others disagreed (the worst of a poor fit)
  uint64_t solves = 0, solves_converged = 0, proposals = 0;
  std::size_t views_in_window = 0;
  std::string last_view_verdict;   // empty when the last view had edges
  std::string last_solve_verdict;  // the solver's
  std::string last_decision;       // RefinementDecision's why
  CorrectionTest last_correction;  // of the last converged solve against the rig in force
  double last_solve_ms = 0, last_view_ms = 0;
  int64_t last_view_ns = 0;
};

struct RefinementProposal {
  Eigen::Isometry3d T_cam_lidar = Eigen::Isometry3d::Identity();
  ExtrinsicSolution solution;
  CorrectionTest correction;  // against the rig in force when proposed
  std::size_t views = 0;
  int64_t first_view_ns = 0, last_view_ns = 0;
  std::string summary;  // one line for the provenance and the log
};

class OnlineExtrinsicRefiner {
 public:
  // Validates the config and the intrinsics (std::invalid_argument naming the key or input).
  OnlineExtrinsicRefiner(OnlineRefinementConfig config, camera::CameraIntrinsics intrinsics,
                         const Eigen::Isometry3d& T_lidar_body, const Eigen::Isometry3d& T_cam_lidar);
  ~OnlineExtrinsicRefiner();

  void add_scan(const lio::ScanResult& scan);
  // Whether a frame exposed at stamp_ns would be taken (cheap: the caller converts to degC only then).
  bool wants_frame(int64_t stamp_ns) const;
  // A frame in degC (NaN where unconvertible) of the intrinsics' size; throws std::invalid_argument
  // otherwise.
  void add_frame(int64_t stamp_ns, cv::Mat1f temperature_c);
  // Builds the views the cloud now allows and solves after each; a proposal when the decision makes one.
  std::optional<RefinementProposal> step();

  // A new rig in force (a proposal applied, calib-apply, a rollback): decisions against it from now on.
  void set_in_force(const camera::CameraIntrinsics& intrinsics, const Eigen::Isometry3d& T_cam_lidar);
  const Eigen::Isometry3d& in_force() const { return T_cam_lidar_; }
  const OnlineRefinementStatus& status() const { return status_; }
  const OnlineRefinementConfig& config() const { return config_; }

 private:
  struct View;
  struct HeldFrame {
    int64_t stamp_ns = 0;
    cv::Mat1f temperature_c;
  };
  bool build_view(const HeldFrame& frame);
  std::optional<RefinementProposal> solve();

  OnlineRefinementConfig config_;
  camera::CameraIntrinsics intrinsics_;
  Eigen::Isometry3d T_lidar_body_;
  Eigen::Isometry3d T_cam_lidar_;
  LioCloudWindow cloud_;
  std::deque<HeldFrame> held_;
  std::deque<std::unique_ptr<View>> views_;
  std::optional<Eigen::Isometry3d> last_view_pose_;
  int64_t next_frame_ns_ = 0;
  ExtrinsicSolverConfig solver_config_;  // config_.solver with the online overrides
  RefinementDecision decision_;
  OnlineRefinementStatus status_;
};

}  // namespace thermolio::calib
