#pragma once
// Registers session B onto session A on geometry alone (issue 13 section 2): the pose T_A_B that maps
// points of B's LIO world into A's. The pipeline only wires the stages together:
//   1. both maps thinned to a fine and a coarse level (AlignCloud), normals on each (CloudNormals);
//   2. global search over yaw and translation on the coarse level (GlobalSearch: gravity is known in both
//      frames, z up, so roll and pitch are not searched);
//   3. the best `refined_hypotheses` poses refined by GICP on the coarse level (FineRegistration); those
//      it brings to one pose count as one, and the pose that lays most of B onto A's surface is refined by
//      GICP on the fine level;
//   4. the figures at the final pose (SurfaceAgreement of all of B and of its structure, FreeSpaceCheck,
//      tilt, refinement, peak ratio) and the verdict (AlignmentAcceptance): trustworthy, or the reasons why
//      not.
// The result always carries the best pose found and its figures; a caller must not use the pose unless
// `trustworthy`.
//
// Single-threaded; no I/O (the command loads the sessions and prints). Progress goes through an explicit
// callback slot.
#include <Eigen/Geometry>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "clients/analyze/align/AlignmentAcceptance.hpp"
#include "clients/analyze/align/FineRegistration.hpp"
#include "clients/analyze/align/FreeSpaceCheck.hpp"
#include "clients/analyze/align/GlobalSearch.hpp"
#include "clients/analyze/trajectory/TumTrajectory.hpp"
#include "common/config/Key.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::align {

struct AlignConfig {
  double fine_leaf_m = config::key(&fine_leaf_m, "fine_leaf_m", 0.1, {0.01, 5.0},
                                   "Fine level: the maps thinned to a point per cube of this edge, m");
  double coarse_leaf_m = config::key(&coarse_leaf_m, "coarse_leaf_m", 0.2, {0.02, 10.0},
                                     "Coarse level (global search, first GICP), m");
  double fine_normal_radius_m = config::key(&fine_normal_radius_m, "fine_normal_radius_m", 0.25, {0.02, 20.0},
                                            "Normals of the fine level from neighbours within this, m");
  double coarse_normal_radius_m = config::key(&coarse_normal_radius_m, "coarse_normal_radius_m", 0.5,
                                              {0.04, 50.0}, "Normals of the coarse level, m");
  int refined_hypotheses = config::key(&refined_hypotheses, "refined_hypotheses", 3, {1, 50},
                                       "Poses of the global search refined on the coarse level and compared");
  double coarse_neighbour_distance_m =
      config::key(&coarse_neighbour_distance_m, "coarse_neighbour_distance_m", 0.4, {0.001, 20.0},
                  "Coarse agreement (choosing among poses): a point of B needs a point of A within this ...");
  double coarse_surface_distance_m = config::key(&coarse_surface_distance_m, "coarse_surface_distance_m", 0.1,
                                                 {0.001, 10.0}, "... and lies within this of A's surface, m");
  double neighbour_distance_m =
      config::key(&neighbour_distance_m, "neighbour_distance_m", 0.2, {0.001, 10.0},
                  "Fine agreement (overlap, RMSE): a point of B needs a point of A within this ...");
  double surface_distance_m = config::key(&surface_distance_m, "surface_distance_m", 0.05, {0.001, 5.0},
                                          "... and lies within this of A's surface, m");
  double structure_min_curvature =
      config::key(&structure_min_curvature, "structure_min_curvature", 0.08, {0.0, 0.34},
                  "B's structure (edges, corners, posts): fine points whose surface variation is above this");
  GlobalSearchConfig global = config::group(&global, "global");
  FineRegistrationConfig gicp = config::group(&gicp, "gicp");
  FreeSpaceConfig free_space = config::group(&free_space, "free_space");
  AcceptanceConfig accept = config::group(&accept, "accept");

  // The keys' own checks and fine_leaf_m < coarse_leaf_m; throws std::invalid_argument naming `where`.
  void validate(const std::string& where = "AlignConfig") const;
};

// One session as the aligner takes it: its map's voxels and, when saved, its trajectory (for the
// viewpoints of the free-space check; may be null).
struct SessionMap {
  std::string name;  // for messages
  std::span<const fusion::VoxelRecord> voxels;
  const Trajectory* trajectory = nullptr;
};

// A pose of the global search and what its coarse refinement made of it.
struct HypothesisOutcome {
  PoseHypothesis global;
  Eigen::Isometry3d coarse = Eigen::Isometry3d::Identity();  // after GICP on the coarse level (if refined)
  bool refined = false;
  double coarse_overlap_fraction = 0;
  // The better-supported hypothesis whose coarse pose this one's coarse pose coincides with (GICP brought
  // both into one basin: one pose, not a rival), or -1.
  int joins = -1;
};

struct StageTime {
  std::string stage;
  double seconds = 0;      // wall clock
  double cpu_seconds = 0;  // the process's CPU time (std::clock): what the stage costs on a shared machine
};

struct AlignResult {
  bool trustworthy = false;
  Eigen::Isometry3d a_from_b = Eigen::Isometry3d::Identity();  // the best pose found; use only if trustworthy
  AlignmentFigures figures;
  std::vector<std::string> refusals;  // why not trustworthy (empty when it is)
  std::vector<std::string> warnings;  // e.g. a check that could not run
  std::size_t fine_points_a = 0, fine_points_b = 0, coarse_points_a = 0, coarse_points_b = 0;
  std::size_t keypoints_a = 0, keypoints_b = 0, pairs = 0;
  std::vector<HypothesisOutcome> hypotheses;  // the global search's, best supported first
  // Index into hypotheses: the best supported of the basin whose coarse pose laid most of B onto A. The
  // refinement checks compare the final pose with its global pose.
  int chosen_hypothesis = -1;
  int coarse_iterations = 0, fine_iterations = 0;
  std::vector<StageTime> stages;
};

class SessionAligner {
 public:
  // Throws std::invalid_argument when the config is not valid (AlignConfig::validate).
  explicit SessionAligner(const AlignConfig& config);

  // Called with a line at the start of each stage (e.g. to print on stderr).
  void set_progress(std::function<void(std::string_view)> progress) { progress_ = std::move(progress); }

  AlignResult align(const SessionMap& a, const SessionMap& b) const;

 private:
  AlignConfig config_;
  std::function<void(std::string_view)> progress_;
};

}  // namespace thermolio::analyze::align
