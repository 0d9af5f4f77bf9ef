#pragma once
// When an alignment of two sessions is trustworthy: the figures the aligner measured at its final pose, and
// the rules they must all pass. A wrong registration must never pass as a good one, and overlap alone
// cannot tell: a lone wall laid onto another wall overlaps well and fits to a centimetre. So several
// independent witnesses must agree:
//  - overlap and RMSE: enough of B lies on A's surface, closely (the sessions do overlap);
//  - constraint: those inliers fix every direction of the pose (not a slide along a wall or a corridor);
//  - structure: B's edges, corners and posts lie on A's surfaces about as often as all of B's points do (a
//    wrong pose that lays planes onto planes leaves the rest of the structure in the air);
//  - tilt: the pose keeps the two gravity-aligned frames aligned (LIO holds gravity to ~0.3 deg; a wrong
//    fit of a few planes tilts freely);
//  - refinement: GICP ended near the global search's pose (it refined the pose, it did not wander off);
//  - peak: the global search's pose had clearly more support than any other distinct pose (not one of
//    several equal chance alignments, nor a repeated structure);
//  - free space: neither session has surfaces where the other's LiDAR saw through (FreeSpaceCheck.hpp;
//    only when both sessions have their trajectory, else a warning says it was not checked).
#include <optional>
#include <string>
#include <vector>

#include "clients/analyze/align/FreeSpaceCheck.hpp"
#include "clients/analyze/align/SurfaceAgreement.hpp"
#include "common/config/Key.hpp"

namespace thermolio::analyze::align {

struct AcceptanceConfig {
  double min_overlap_fraction = config::key(&min_overlap_fraction, "min_overlap_fraction", 0.3, {0.0, 1.0},
                                            "Fraction of B's fine points on A's surface at least");
  double max_rmse_m = config::key(&max_rmse_m, "max_rmse_m", 0.035, {0.0, 10.0},
                                  "Point-to-plane RMSE of those inliers at most, m");
  double min_constraint = config::key(&min_constraint, "min_constraint", 0.02, {0.0, 1.0},
                                      "Weakest direction's share of the inliers' constraint at least");
  double min_structure_ratio =
      config::key(&min_structure_ratio, "min_structure_ratio", 0.7, {0.0, 10.0},
                  "Overlap of B's structure (edges, corners, posts) over the overlap of all of B at least");
  double max_tilt_deg = config::key(&max_tilt_deg, "max_tilt_deg", 1.0, {0.0, 180.0},
                                    "Roll/pitch of the pose at most (both frames are gravity-aligned), deg");
  double max_refinement_turn_deg =
      config::key(&max_refinement_turn_deg, "max_refinement_turn_deg", 1.5, {0.0, 180.0},
                  "GICP may turn the global pose by at most this, deg ...");
  double max_refinement_shift_m =
      config::key(&max_refinement_shift_m, "max_refinement_shift_m", 0.5, {0.0, 100.0},
                  "... and move B's points by at most this (RMS), m");
  double min_peak_ratio =
      config::key(&min_peak_ratio, "min_peak_ratio", 1.3, {1.0, 1000.0},
                  "Global support of the pose over the best distinct other pose at least");
  double max_free_space_conflict =
      config::key(&max_free_space_conflict, "max_free_space_conflict", 0.01, {0.0, 1.0},
                  "Fraction of a session's observed cells the other saw through at most (each way)");
};

struct AlignmentFigures {
  SurfaceAgreement agreement;  // fine level, at the final pose
  SurfaceAgreement structure;  // the same for B's structure points only (structure_min_curvature)
  double structure_ratio = 0;  // structure.overlap_fraction / agreement.overlap_fraction
  double yaw_deg = 0;
  double tilt_deg = 0;                // angle between A's z and B's z in A's frame
  double refinement_turn_deg = 0;     // final pose against the global search's pose it started from
  double refinement_shift_m = 0;      // RMS displacement of B's fine points between the two
  std::size_t global_support = 0;     // B keypoints that agreed with the global pose
  std::size_t runner_up_support = 0;  // the same for the best distinct other pose (0: none)
  double peak_ratio = 0;              // global_support / runner_up_support (infinity without a runner-up)
  // Both ways, when both sessions have viewpoints.
  std::optional<FreeSpaceConflicts> a_sees_through_b, b_sees_through_a;
};

// Every rule the figures break, one sentence each naming the figure, its value and the limit; empty when
// the alignment is trustworthy.
std::vector<std::string> refusal_reasons(const AlignmentFigures& figures, const AcceptanceConfig& config);

}  // namespace thermolio::analyze::align
