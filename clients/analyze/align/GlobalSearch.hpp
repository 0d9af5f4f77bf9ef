#pragma once
// The global stage of the alignment: where session B lies in session A's frame with no initial guess (the
// sessions may start metres and tens of degrees apart).
//
// Both LIO worlds are gravity-aligned (z up, to ~0.3 deg), so the search is over yaw and translation only
// (4 degrees of freedom; roll and pitch are left to the refinement, which must keep them small):
//  1. keypoints: the points of each coarse cloud whose neighbourhood is not flat (surface variation above
//     keypoint_min_curvature: edges, corners, posts, steps), evenly thinned to max_keypoints;
//  2. their FPFH descriptors (Rusu et al. 2009, PCL's FPFHEstimation over the whole cloud), and for each
//     keypoint of B its feature_neighbours nearest keypoints of A in descriptor space: candidate pairs,
//     most of them wrong on a scene of repeated shapes;
//  3. a sweep over yaw (every yaw_step_deg through 360 deg): each pair (b, a) votes for the translation
//     a - Rz(yaw) b in a 3-D grid of translation_bin_m cells. The right pairs agree on one cell at the
//     right yaw; wrong ones scatter. A Hough transform rather than RANSAC: deterministic, the whole yaw
//     circle is searched, and the runner-up pose comes for free (the alignment's ambiguity check);
//  4. the best-voted cells become hypotheses: the pairs within consensus_distance_m of the cell's pose are
//     its inliers, and the 4-DoF least-squares pose of the inliers (closed form) replaces the cell's, twice;
//     a hypothesis scores the number of distinct B keypoints among its inliers. A pose that puts B's
//     keypoints within hypothesis_separation_m (RMS) of a better one's is dropped.
// Single-threaded; no state between calls.
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "clients/analyze/align/AlignCloud.hpp"
#include "common/config/Key.hpp"

namespace thermolio::analyze::align {

struct GlobalSearchConfig {
  double keypoint_min_curvature =
      config::key(&keypoint_min_curvature, "keypoint_min_curvature", 0.02, {0.0, 0.34},
                  "A coarse point is a keypoint when its surface variation (0 flat .. 1/3) is above this");
  int max_keypoints = config::key(&max_keypoints, "max_keypoints", 5000, {100, 200000},
                                  "Keypoints per session at most (evenly thinned beyond)");
  double feature_radius_m =
      config::key(&feature_radius_m, "feature_radius_m", 1.0, {0.05, 20.0}, "FPFH descriptor radius, m");
  int feature_neighbours = config::key(&feature_neighbours, "feature_neighbours", 4, {1, 50},
                                       "Candidate pairs per keypoint of B: its nearest keypoints of A in "
                                       "descriptor space");
  double yaw_step_deg =
      config::key(&yaw_step_deg, "yaw_step_deg", 2.0, {0.1, 30.0}, "Yaw sweep step of the voting, deg");
  double translation_bin_m = config::key(&translation_bin_m, "translation_bin_m", 0.5, {0.05, 10.0},
                                         "Translation cell of the voting, m");
  double consensus_distance_m = config::key(&consensus_distance_m, "consensus_distance_m", 0.5, {0.01, 10.0},
                                            "A pair agrees with a pose when a - T b is within this, m");
  int hypotheses = config::key(&hypotheses, "hypotheses", 4, {1, 50}, "Distinct poses returned at most");
  double hypothesis_separation_m =
      config::key(&hypothesis_separation_m, "hypothesis_separation_m", 1.5, {0.0, 100.0},
                  "Poses that put B's keypoints within this of each other (RMS) count as one, m");
};

struct PoseHypothesis {
  Eigen::Isometry3d a_from_b = Eigen::Isometry3d::Identity();  // maps B's points into A's frame; yaw + t only
  double yaw_deg = 0;
  std::size_t inlier_keypoints = 0;  // distinct B keypoints with a pair that agrees
  std::size_t inlier_pairs = 0;
};

struct GlobalSearchResult {
  std::vector<PoseHypothesis> hypotheses;  // best first; empty when no pair agreed with any pose
  std::size_t keypoints_a = 0, keypoints_b = 0, pairs = 0;
};

class GlobalSearch {
 public:
  explicit GlobalSearch(const GlobalSearchConfig& config) : config_(config) {}
  // a and b: the coarse clouds, with normals (estimate_normals). Throws std::invalid_argument when either has
  // no normals.
  GlobalSearchResult search(const AlignCloud& a, const AlignCloud& b) const;

 private:
  GlobalSearchConfig config_;
};

}  // namespace thermolio::analyze::align
