#include "common/lio/IteratedUpdate.hpp"

#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace thermolio::lio {
namespace {

std::string describe(const Eigen::Matrix<double, 6, 1>& u, const Eigen::Matrix3d& R) {
  char text[120];
  if (u.tail<3>().norm() >= u.head<3>().norm()) {
    const Eigen::Vector3d t = u.tail<3>().normalized();
    std::snprintf(text, sizeof text, "translation along world (%.2f, %.2f, %.2f)", t.x(), t.y(), t.z());
  } else {
    const Eigen::Vector3d a = (R * u.head<3>()).normalized();
    std::snprintf(text, sizeof text, "rotation about world (%.2f, %.2f, %.2f)", a.x(), a.y(), a.z());
  }
  return text;
}

}  // namespace

void IteratedUpdate::associate(const NavState& x, std::span<const Eigen::Vector3f> points, const VoxelMap& map) {
  matches_.resize(points.size());
  const Eigen::Matrix3f R = (x.R * x.R_il).cast<float>();
  const Eigen::Vector3f t = (x.R * x.t_il + x.p).cast<float>();
  const std::size_t k = std::size_t(config_.plane_neighbours);
  const float max_d = float(config_.plane_max_neighbour_distance_m);
  const float fit_d = float(config_.plane_fit_max_distance_m);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f w = R * points[i] + t;
    Match& m = matches_[i];
    m.valid = false;
    if (map.nearest(w, k, max_d, neighbours_) < k) continue;
    if (const auto plane = fit_plane(neighbours_, fit_d)) {
      m.plane = *plane;
      m.valid = true;
    }
  }
}

UpdateReport IteratedUpdate::update(NavState& x, ErrorCovariance& P, std::span<const Eigen::Vector3f> points,
                                    const VoxelMap& map) {
  UpdateReport report;
  const bool ext = config_.estimate_extrinsic;
  const int dim = ext ? kErrorDim : kFilterDimNoExtrinsic;
  const NavState prior = x;
  const Eigen::MatrixXd P_prior = P.topLeftCorner(dim, dim);
  const Eigen::MatrixXd P_inv = P_prior.ldlt().solve(Eigen::MatrixXd::Identity(dim, dim));
  const double info_per_residual = 1.0 / (config_.point_to_plane_sigma_m * config_.point_to_plane_sigma_m);

  Eigen::MatrixXd A(dim, dim);
  Eigen::VectorXd b(dim);
  NavState associated_at = x;
  bool have_A = false;
  for (int iter = 0; iter < config_.max_iterations; ++iter) {
    if (iter == 0) {
      associate(x, points, map);
    } else {
      const ErrorVector moved = x.boxminus(associated_at);
      if (moved.segment<3>(err::kRot).norm() > config_.reassociate_rotation_rad ||
          moved.segment<3>(err::kPos).norm() > config_.reassociate_translation_m) {
        associate(x, points, map);
        associated_at = x;
      }
    }
    // H^T H and H^T r over the valid residuals at the current iterate.
    Eigen::Matrix<double, 12, 12> HtH = Eigen::Matrix<double, 12, 12>::Zero();
    Eigen::Matrix<double, 12, 1> Htr = Eigen::Matrix<double, 12, 1>::Zero();
    double range_sq_sum = 0;
    int count = 0;
    const Eigen::Matrix3d Rt = x.R.transpose();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Match& m = matches_[i];
      if (!m.valid) continue;
      const Eigen::Vector3d q = points[i].cast<double>();
      const Eigen::Vector3d qb = x.R_il * q + x.t_il;
      const Eigen::Vector3d n = m.plane.normal.cast<double>();
      const double r = n.dot(x.R * qb + x.p) + double(m.plane.offset);
      const double range = qb.norm();
      if (!(1.0 - 0.9 * std::abs(r) / std::sqrt(std::max(range, 1e-6)) > config_.plane_min_score)) continue;
      Eigen::Matrix<double, 12, 1> h;
      const Eigen::Vector3d n_body = Rt * n;
      h.segment<3>(0) = qb.cross(n_body);
      h.segment<3>(3) = n;
      if (ext) {
        h.segment<3>(6) = q.cross(x.R_il.transpose() * n_body);
        h.segment<3>(9) = n_body;
      } else {
        h.tail<6>().setZero();
      }
      HtH.selfadjointView<Eigen::Upper>().rankUpdate(h);
      Htr += h * r;
      range_sq_sum += range * range;
      ++count;
    }
    HtH = HtH.selfadjointView<Eigen::Upper>();
    report.residuals = count;
    if (count < 6) break;  // no information on the pose: the state stays the prior

    // Degeneracy of the pose part, in scaled (dimensionless) coordinates y = S^-1 d, S = diag(I/L, I).
    const double L = std::sqrt(range_sq_sum / count);
    Eigen::Matrix<double, 6, 1> s;
    s << 1 / L, 1 / L, 1 / L, 1, 1, 1;
    const Eigen::Matrix<double, 6, 6> pose_info = HtH.topLeftCorner<6, 6>();
    const Eigen::Matrix<double, 6, 6> scaled = s.asDiagonal() * pose_info * s.asDiagonal() / double(count);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(scaled);
    report.normalised_min_eigenvalue = eig.eigenvalues()(0);
    report.min_information_eigenvalue =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(pose_info, Eigen::EigenvaluesOnly)
            .eigenvalues()(0) * info_per_residual;

    // H's columns are the pose (error-state 0..5) and, with the extrinsic, its 6 (error-state 18..23).
    A = P_inv;
    A.topLeftCorner<6, 6>() += HtH.topLeftCorner<6, 6>() * info_per_residual;
    const ErrorVector from_prior = x.boxminus(prior);
    b = -P_inv * from_prior.head(dim);
    b.head<6>() -= Htr.head<6>() * info_per_residual;
    if (ext) {
      A.block<6, 6>(0, err::kExtRot) += HtH.block<6, 6>(0, 6) * info_per_residual;
      A.block<6, 6>(err::kExtRot, 0) += HtH.block<6, 6>(6, 0) * info_per_residual;
      A.block<6, 6>(err::kExtRot, err::kExtRot) += HtH.block<6, 6>(6, 6) * info_per_residual;
      b.segment<6>(err::kExtRot) -= Htr.segment<6>(6) * info_per_residual;
    }
    const Eigen::VectorXd d = A.ldlt().solve(b);
    have_A = true;
    ErrorVector step = ErrorVector::Zero();
    step.head(dim) = d;

    report.degenerate = false;
    report.weak_directions.clear();
    Eigen::Matrix<double, 6, 1> y = step.head<6>().cwiseQuotient(s);
    for (int j = 0; j < 6; ++j) {
      if (eig.eigenvalues()(j) >= config_.degenerate_min_eigenvalue) break;
      const Eigen::Matrix<double, 6, 1> u = eig.eigenvectors().col(j);
      y -= u * u.dot(y);
      if (!report.weak_directions.empty()) report.weak_directions += "; ";
      report.weak_directions += describe(u, x.R);
      report.degenerate = true;
    }
    step.head<6>() = y.cwiseProduct(s);

    x = x.boxplus(step);
    report.iterations = iter + 1;
    report.updated = true;
    if (step.segment<3>(err::kRot).norm() < config_.convergence_rotation_rad &&
        step.segment<3>(err::kPos).norm() < config_.convergence_translation_m) {
      report.converged = true;
      break;
    }
  }
  if (have_A) {
    const Eigen::MatrixXd P_post = A.ldlt().solve(Eigen::MatrixXd::Identity(dim, dim));
    P.topLeftCorner(dim, dim) = 0.5 * (P_post + P_post.transpose());
  }
  return report;
}

}  // namespace thermolio::lio
