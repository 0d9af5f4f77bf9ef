#pragma once
// The refinement stage of the alignment: Generalized-ICP (Segal, Haehnel, Thrun 2009; PCL's
// GeneralizedIterativeClosestPoint) from a pose of the global search, first on the coarse clouds with a wide
// correspondence distance (it pulls in the global stage's ~bin-sized error), then on the fine clouds with a
// narrow one (accuracy). Full 6 DoF: roll and pitch are free here, so the caller can check that the result
// stays gravity-aligned (both frames are) instead of having it forced.
//
// The clouds' GICP covariances are computed once and kept, so the coarse level may refine several
// hypotheses at the cost of their iterations only. Single-threaded; holds references to the clouds given,
// which must outlive it. PCL stays in the .cpp.
#include <Eigen/Geometry>
#include <memory>

#include "clients/analyze/align/AlignCloud.hpp"
#include "common/config/Key.hpp"

namespace thermolio::analyze::align {

struct FineRegistrationConfig {
  double coarse_max_correspondence_m =
      config::key(&coarse_max_correspondence_m, "coarse_max_correspondence_m", 1.0, {0.01, 20.0},
                  "GICP on the coarse clouds: pairs farther apart are left out, m");
  int coarse_iterations = config::key(&coarse_iterations, "coarse_iterations", 30, {1, 500},
                                      "GICP iterations on the coarse clouds at most");
  double fine_max_correspondence_m =
      config::key(&fine_max_correspondence_m, "fine_max_correspondence_m", 0.3, {0.005, 5.0},
                  "GICP on the fine clouds: pairs farther apart are left out, m");
  int fine_iterations = config::key(&fine_iterations, "fine_iterations", 30, {1, 500},
                                    "GICP iterations on the fine clouds at most");
  int covariance_neighbours = config::key(&covariance_neighbours, "covariance_neighbours", 20, {5, 100},
                                          "Neighbours of a point's GICP covariance");
  double translation_epsilon_m =
      config::key(&translation_epsilon_m, "translation_epsilon_m", 1e-4, {1e-8, 0.1},
                  "GICP stops when an iteration moves the translation less than this, m ...");
  double rotation_epsilon = config::key(&rotation_epsilon, "rotation_epsilon", 1e-5, {1e-9, 0.1},
                                        "... and the rotation matrix's entries less than this (~rad)");
};

struct RefinementStep {
  Eigen::Isometry3d a_from_b = Eigen::Isometry3d::Identity();
  int iterations = 0;
};

class FineRegistration {
 public:
  // a_* the target (session A), b_* the source (session B); points only are used.
  FineRegistration(const FineRegistrationConfig& config, const AlignCloud& a_coarse,
                   const AlignCloud& b_coarse, const AlignCloud& a_fine, const AlignCloud& b_fine);
  ~FineRegistration();
  FineRegistration(const FineRegistration&) = delete;
  FineRegistration& operator=(const FineRegistration&) = delete;

  RefinementStep refine_coarse(const Eigen::Isometry3d& guess);
  RefinementStep refine_fine(const Eigen::Isometry3d& guess);

 private:
  struct Levels;  // PCL's GICP objects, one per level
  FineRegistrationConfig config_;
  std::unique_ptr<Levels> levels_;
};

}  // namespace thermolio::analyze::align
