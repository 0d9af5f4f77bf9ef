#include "common/render/ViewCamera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "common/util/Percentile.hpp"

namespace thermolio::render {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The fitted view leaves this much room around the cloud (1.12: 6 % on each side).
constexpr double kFitMargin = 1.12;
// Robust extent: a few stray voxels (a reflection, a passer-by) must not shrink the model to a dot.
constexpr double kLowPercentile = 0.5, kHighPercentile = 99.5;
// Voxels this far (relative to the extent) outside the robust extent are strays for the perspective fit.
constexpr double kInlierPad = 0.1;
// Extents are computed on at most this many voxels (evenly strided): percentiles need no more.
constexpr std::size_t kMaxSamples = 1 << 18;
// A cloud of one point (or a flat one seen edge-on) still gets a finite view.
constexpr double kMinHalfExtentM = 0.05;

struct Interval {
  double lo = 0, hi = 0;
};

Interval percentiles(std::vector<float>& values, double low_pct = kLowPercentile,
                     double high_pct = kHighPercentile) {
  return {util::percentile(values, low_pct, util::PercentileMethod::kNearest),
          util::percentile(values, high_pct, util::PercentileMethod::kNearest)};
}

// Robust extent of the voxels along the three rows of R (world axes when R is the identity).
std::array<Interval, 3> robust_extent(std::span<const fusion::VoxelRecord> voxels, const Eigen::Matrix3d& R) {
  const std::size_t stride = std::max<std::size_t>(1, voxels.size() / kMaxSamples);
  std::array<std::vector<float>, 3> axis;
  for (auto& a : axis) a.reserve(voxels.size() / stride + 1);
  const Eigen::Matrix3f Rf = R.cast<float>();
  for (std::size_t i = 0; i < voxels.size(); i += stride) {
    const Eigen::Vector3f& p = voxels[i].position_m;
    if (!p.allFinite()) continue;
    const Eigen::Vector3f c = Rf * p;
    for (int k = 0; k < 3; ++k) axis[static_cast<std::size_t>(k)].push_back(c[k]);
  }
  if (axis[0].empty()) {
    // The strided sample may have hit only non-finite voxels; look at all of them before giving up.
    for (const auto& v : voxels) {
      if (!v.position_m.allFinite()) continue;
      const Eigen::Vector3f c = Rf * v.position_m;
      for (int k = 0; k < 3; ++k) axis[static_cast<std::size_t>(k)].push_back(c[k]);
    }
  }
  if (axis[0].empty()) throw std::invalid_argument("no voxel has a finite position");
  return {percentiles(axis[0]), percentiles(axis[1]), percentiles(axis[2])};
}

// Rows right, down, forward of a camera looking along `forward` with `up` shown upwards; looking along up
// itself, the image's up is the horizontal direction `horizontal` points away from (a plan view keeps the
// azimuth's orientation).
Eigen::Matrix3d look_rotation(const Eigen::Vector3d& forward, const Eigen::Vector3d& up,
                              const Eigen::Vector3d& horizontal) {
  const Eigen::Vector3d f = forward.normalized();
  Eigen::Vector3d right = f.cross(up);
  if (right.norm() < 1e-6) right = up.cross(horizontal);
  right.normalize();
  const Eigen::Vector3d down = f.cross(right);
  Eigen::Matrix3d R;
  R.row(0) = right.transpose();
  R.row(1) = down.transpose();
  R.row(2) = f.transpose();
  return R;
}

// The box fit ignores perspective (the near half of the cloud looks larger than the far half): project a
// sample of the voxels and move the eye so that their robust pixel extent fills the viewport, centred
// (re-centring only when the target is automatic). A few rounds converge: the extent scales nearly
// inversely with the distance.
// Only voxels inside `inliers` (the robust extent in view axes, padded) count, and of them all: the robust
// extent already dropped the strays, and in perspective the outermost voxels of a ground plane are a
// corner that must not be cut.
void refine_perspective_fit(std::span<const fusion::VoxelRecord> voxels, bool recentre,
                            const std::array<Interval, 3>& inliers, const Viewport& viewport,
                            ViewCamera& cam) {
  constexpr std::size_t kRefineSamples = 20000;
  constexpr int kRounds = 6;
  const std::size_t stride = std::max<std::size_t>(1, voxels.size() / kRefineSamples);
  const Eigen::Vector3d right = cam.R_cam_world.row(0).transpose().cast<double>();
  const Eigen::Vector3d down = cam.R_cam_world.row(1).transpose().cast<double>();
  const Eigen::Vector3d forward = cam.R_cam_world.row(2).transpose().cast<double>();
  const double w = viewport.width_px, h = viewport.height_px;
  std::vector<float> us, vs, depths;
  for (int round = 0; round < kRounds; ++round) {
    us.clear();
    vs.clear();
    depths.clear();
    for (std::size_t i = 0; i < voxels.size(); i += stride) {
      float u = 0, v = 0, depth = 0;
      const Eigen::Vector3f& p = voxels[i].position_m;
      if (!p.allFinite()) continue;
      const Eigen::Vector3f c = cam.R_cam_world * p;
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        const auto& e = inliers[static_cast<std::size_t>(k)];
        inside &= c[k] >= e.lo && c[k] <= e.hi;
      }
      if (inside && cam.project(p, u, v, depth)) {
        us.push_back(u);
        vs.push_back(v);
        depths.push_back(depth);
      }
    }
    if (us.size() < 2) return;
    const auto [u_lo, u_hi] = std::minmax_element(us.begin(), us.end());
    const auto [v_lo, v_hi] = std::minmax_element(vs.begin(), vs.end());
    const Interval iu{*u_lo, *u_hi}, iv{*v_lo, *v_hi};
    double distance = cam.target_distance_m();
    Eigen::Vector3d target = cam.target_m;
    if (recentre) {
      const double du = 0.5 * (iu.lo + iu.hi) - cam.cx_px, dv = 0.5 * (iv.lo + iv.hi) - cam.cy_px;
      target += (du * right + dv * down) * distance / cam.focal_px;
    }
    // Without re-centring the extent must fit on both sides of the centre.
    const double bw = recentre ? iu.hi - iu.lo : 2 * std::max(cam.cx_px - iu.lo, iu.hi - cam.cx_px);
    const double bh = recentre ? iv.hi - iv.lo : 2 * std::max(cam.cy_px - iv.lo, iv.hi - cam.cy_px);
    const double zoom = std::clamp(kFitMargin * std::max(bw / w, bh / h), 0.25, 4.0);
    // The extent is set by the nearer voxels: an image size ~ 1 / depth scales by 1 / zoom when the eye
    // moves by (zoom - 1) times their depth (moving by the target's distance would overshoot).
    const double near_depth = percentiles(depths, 1, 99).lo;
    distance = std::max(distance + (zoom - 1) * near_depth, 1e-3);
    cam.target_m = target;
    cam.eye_m = (target - forward * distance).cast<float>();
    cam.near_m = static_cast<float>(std::max(1e-3, 1e-4 * distance));
  }
}

}  // namespace

ViewCamera fit_view(std::span<const fusion::VoxelRecord> voxels, const RenderConfig& config,
                    const Viewport& viewport) {
  const Eigen::Vector3d up = config.up.normalized();
  // A horizontal basis (e1, e2) about `up`: world x projected on the horizontal plane (y if x is up).
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - up * up.x();
  if (e1.norm() < 1e-3) e1 = Eigen::Vector3d::UnitY() - up * up.y();
  e1.normalize();
  const Eigen::Vector3d e2 = up.cross(e1);
  const double az = config.azimuth_deg * kDeg, el = config.elevation_deg * kDeg;
  const Eigen::Vector3d horizontal = std::cos(az) * e1 + std::sin(az) * e2;
  const Eigen::Vector3d towards_eye = std::cos(el) * horizontal + std::sin(el) * up;

  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  if (config.target_m) {
    target = *config.target_m;
  } else if (config.eye_m) {
    const auto world = robust_extent(voxels, Eigen::Matrix3d::Identity());
    target = {0.5 * (world[0].lo + world[0].hi), 0.5 * (world[1].lo + world[1].hi),
              0.5 * (world[2].lo + world[2].hi)};
  }
  const Eigen::Vector3d forward = config.eye_m ? Eigen::Vector3d(target - *config.eye_m) : -towards_eye;
  const Eigen::Matrix3d R = look_rotation(forward, up, horizontal);

  // Extent in view axes, about the target (given) or about the extent's own centre (automatic).
  const auto ext = robust_extent(voxels, R);
  Eigen::Vector3d centre_view(0.5 * (ext[0].lo + ext[0].hi), 0.5 * (ext[1].lo + ext[1].hi),
                              0.5 * (ext[2].lo + ext[2].hi));
  if (config.target_m || config.eye_m) centre_view = R * target;
  Eigen::Vector3d half;
  for (int k = 0; k < 3; ++k) {
    const auto& e = ext[static_cast<std::size_t>(k)];
    half[k] = std::max({centre_view[k] - e.lo, e.hi - centre_view[k], kMinHalfExtentM});
  }
  target = R.transpose() * centre_view;

  ViewCamera cam;
  cam.projection = config.projection;
  cam.R_cam_world = R.cast<float>();
  cam.target_m = target;
  cam.cx_px = static_cast<float>(viewport.x_px + 0.5 * viewport.width_px);
  cam.cy_px = static_cast<float>(viewport.y_px + 0.5 * viewport.height_px);
  const double w = viewport.width_px, h = viewport.height_px;
  if (config.projection == RenderConfig::Projection::kPerspective) {
    const double tan_v = std::tan(0.5 * config.vertical_fov_deg * kDeg);
    const double tan_h = tan_v * w / h;
    cam.focal_px = static_cast<float>(0.5 * h / tan_v);
    Eigen::Vector3d eye;
    if (config.eye_m) {
      eye = *config.eye_m;
    } else {
      // Far enough that the extent's front face fits the field of view.
      const double distance = half.z() + kFitMargin * std::max(half.x() / tan_h, half.y() / tan_v);
      eye = target - R.row(2).transpose() * distance;
    }
    cam.eye_m = eye.cast<float>();
    cam.near_m = static_cast<float>(std::max(1e-3, 1e-4 * (target - eye).norm()));
    if (!config.eye_m) {
      std::array<Interval, 3> inliers;
      for (std::size_t k = 0; k < 3; ++k) {
        const double pad = kInlierPad * (ext[k].hi - ext[k].lo) + kMinHalfExtentM;
        inliers[k] = {ext[k].lo - pad, ext[k].hi + pad};
      }
      refine_perspective_fit(voxels, !config.target_m, inliers, viewport, cam);
    }
  } else {
    cam.pixels_per_m = static_cast<float>(std::min(w / (2 * half.x()), h / (2 * half.y())) / kFitMargin);
    if (config.eye_m) {
      cam.eye_m = config.eye_m->cast<float>();
      cam.near_m = 0;
    } else {
      // Nothing is "behind" an automatic orthographic camera: every voxel is drawn.
      cam.eye_m = (target - R.row(2).transpose() * (2 * half.z() + 1.0)).cast<float>();
      cam.near_m = std::numeric_limits<float>::lowest();
    }
  }
  return cam;
}

}  // namespace thermolio::render
