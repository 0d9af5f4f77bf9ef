#include "clients/analyze/align/FineRegistration.hpp"

#include <pcl/registration/gicp.h>

#include "clients/analyze/align/PclCloud.hpp"

namespace thermolio::analyze::align {

// In double: the pose a fine level converges to is not blurred by float rounding of the 4x4.
using Gicp = pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ, double>;

// PCL's GICP with its iteration count (a protected member) readable. Not in an anonymous namespace:
// FineRegistration::Levels holds it.
struct CountingGicp : Gicp {
  int iterations() const { return nr_iterations_; }
};

namespace {

void set_up(Gicp& gicp, const FineRegistrationConfig& c, const AlignCloud& a, const AlignCloud& b,
            double max_correspondence_m, int iterations) {
  gicp.setInputTarget(to_pcl(a.points_m));
  gicp.setInputSource(to_pcl(b.points_m));
  gicp.setMaxCorrespondenceDistance(max_correspondence_m);
  gicp.setMaximumIterations(iterations);
  gicp.setCorrespondenceRandomness(c.covariance_neighbours);
  gicp.setTransformationEpsilon(c.translation_epsilon_m);
  gicp.setRotationEpsilon(c.rotation_epsilon);
}

RefinementStep run(CountingGicp& gicp, const Eigen::Isometry3d& guess) {
  pcl::PointCloud<pcl::PointXYZ> aligned;
  gicp.align(aligned, guess.matrix());
  RefinementStep step;
  const Eigen::Matrix4d T = gicp.getFinalTransformation();
  step.a_from_b.linear() =
      Eigen::Quaterniond(Eigen::Matrix3d(T.topLeftCorner<3, 3>())).normalized().toRotationMatrix();
  step.a_from_b.translation() = T.topRightCorner<3, 1>();
  step.iterations = gicp.iterations();
  return step;
}

}  // namespace

struct FineRegistration::Levels {
  CountingGicp coarse, fine;
};

FineRegistration::FineRegistration(const FineRegistrationConfig& config, const AlignCloud& a_coarse,
                                   const AlignCloud& b_coarse, const AlignCloud& a_fine,
                                   const AlignCloud& b_fine)
    : config_(config), levels_(std::make_unique<Levels>()) {
  set_up(levels_->coarse, config_, a_coarse, b_coarse, config_.coarse_max_correspondence_m,
         config_.coarse_iterations);
  set_up(levels_->fine, config_, a_fine, b_fine, config_.fine_max_correspondence_m, config_.fine_iterations);
}

FineRegistration::~FineRegistration() = default;

RefinementStep FineRegistration::refine_coarse(const Eigen::Isometry3d& guess) {
  return run(levels_->coarse, guess);
}
RefinementStep FineRegistration::refine_fine(const Eigen::Isometry3d& guess) {
  return run(levels_->fine, guess);
}

}  // namespace thermolio::analyze::align
