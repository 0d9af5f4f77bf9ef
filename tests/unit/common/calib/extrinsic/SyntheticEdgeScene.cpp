#include "SyntheticEdgeScene.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "common/calib/extrinsic/PointToLineResidual.hpp"
#include "common/camera/PinholeCamera.hpp"

namespace thermolio::calib::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Isometry3d box_pose(const Eigen::Vector3d& centre, double yaw_deg, double roll_deg, double pitch_deg) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  pose.translation() = centre;
  return pose;
}

SceneBox make_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw_deg, double roll_deg,
                  double pitch_deg, double base_c) {
  SceneBox box;
  box.pose = box_pose(centre, yaw_deg, roll_deg, pitch_deg);
  box.half_m = half;
  // Every face of a box differs from its neighbours by at least 3 K.
  box.face_temperature_c = {base_c + 9, base_c, base_c + 3, base_c + 6, base_c - 3, base_c - 6};
  return box;
}

// Slab test in the box frame: distance along the ray and the face it enters through.
std::optional<std::pair<double, int>> intersect_box(const SceneBox& box, const Eigen::Vector3d& origin,
                                                    const Eigen::Vector3d& direction) {
  const Eigen::Matrix3d rt = box.pose.linear().transpose();
  const Eigen::Vector3d o = rt * (origin - box.pose.translation());
  const Eigen::Vector3d d = rt * direction;
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  int face = -1;
  for (int axis = 0; axis < 3; ++axis) {
    const double h = box.half_m(axis);
    if (std::abs(d(axis)) < 1e-12) {
      if (std::abs(o(axis)) > h) return std::nullopt;
      continue;
    }
    const double t1 = (-h - o(axis)) / d(axis), t2 = (h - o(axis)) / d(axis);
    const double lo = std::min(t1, t2), hi = std::max(t1, t2);
    if (lo > t_near) {
      t_near = lo;
      face = 2 * axis + (t1 < t2 ? 0 : 1);  // entering through -h when moving towards +
    }
    t_far = std::min(t_far, hi);
  }
  if (t_far < t_near || t_near <= 1e-9 || face < 0) return std::nullopt;
  return std::make_pair(t_near, face);
}

}  // namespace

// A box that turns a corner towards the sensor: yawed 45 deg (plus yaw_offset_deg) about its own vertical,
// tilted back by tilt_deg about the world's y axis, then turned to the bearing (azimuth, elevation) at which
// it stands. Its -x, +y and +z faces face the sensor, and the three edges between them meet at the corner.
SceneBox corner_box(double distance_m, double azimuth_deg, double elevation_deg, const Eigen::Vector3d& half,
                    double tilt_deg, double yaw_offset_deg, double base_c) {
  const double az = azimuth_deg * kDeg, el = elevation_deg * kDeg;
  const Eigen::Vector3d centre = distance_m * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                                              std::sin(el));
  SceneBox box = make_box(centre, half, 0, 0, 0, base_c);
  box.pose.linear() = (Eigen::AngleAxisd(az, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(-tilt_deg * kDeg, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd((45 + yaw_offset_deg) * kDeg, Eigen::Vector3d::UnitZ()))
                          .toRotationMatrix();
  return box;
}

SyntheticScene calibration_scene() {
  SyntheticScene scene;
  scene.ground_z_m = -6;
  scene.boxes.push_back(corner_box(5.0, -30, 18, {0.5, 0.6, 0.5}, 30, 5, 30));
  scene.boxes.push_back(corner_box(6.0, 0, 22, {0.6, 0.5, 0.6}, 35, -8, 24));
  scene.boxes.push_back(corner_box(5.5, 30, 15, {0.5, 0.5, 0.7}, 25, 10, 35));
  scene.boxes.push_back(corner_box(4.5, -27, -4, {0.4, 0.5, 0.4}, 38, -5, 28));
  scene.boxes.push_back(corner_box(7.0, 3, 0, {0.7, 0.7, 0.6}, 30, 0, 26));
  scene.boxes.push_back(corner_box(6.0, 28, -3, {0.5, 0.6, 0.6}, 33, 7, 32));
  scene.boxes.push_back(corner_box(5.0, -28, -24, {0.5, 0.5, 0.5}, 28, -10, 29));
  scene.boxes.push_back(corner_box(6.5, 0, -21, {0.6, 0.6, 0.5}, 36, 4, 33));
  scene.boxes.push_back(corner_box(5.0, 30, -24, {0.5, 0.4, 0.5}, 31, -3, 25));
  return scene;
}

SyntheticScene vertical_edges_scene() {
  SyntheticScene scene;
  // Tall boxes reaching from below the view to above it: their only depth-continuous edges in view are the
  // vertical ones between front and side faces (tops and bottoms lie outside the image).
  scene.boxes.push_back(make_box({5.0, 1.5, 0.0}, {0.5, 0.5, 10.0}, 60, 0, 0, 30));
  scene.boxes.push_back(make_box({6.0, -2.0, 0.0}, {0.5, 0.5, 10.0}, -60, 0, 0, 24));
  scene.ground_z_m = -50;  // out of view: no horizontal thermal edge at the box bottoms
  scene.wall_temperature_c = 12;
  return scene;
}

std::optional<RayHit> cast_ray(const SyntheticScene& scene, const Eigen::Vector3d& origin,
                               const Eigen::Vector3d& d) {
  std::optional<RayHit> best;
  auto consider = [&](double t, double temperature, int surface) {
    if (t > 1e-9 && (!best || t < best->range_m)) best = RayHit{t, temperature, surface};
  };
  for (std::size_t b = 0; b < scene.boxes.size(); ++b) {
    const SceneBox& box = scene.boxes[b];
    // Bounding-sphere test first (cheap in unoptimised sanitizer builds).
    const Eigen::Vector3d to_centre = box.pose.translation() - origin;
    const double along = to_centre.dot(d);
    if ((to_centre - along * d).squaredNorm() > box.half_m.squaredNorm()) continue;
    if (const auto hit = intersect_box(box, origin, d)) {
      consider(hit->first, box.face_temperature_c[static_cast<std::size_t>(hit->second)],
               static_cast<int>(6 * b) + hit->second);
    }
  }
  if (d.x() > 1e-12) consider((scene.wall_x_m - origin.x()) / d.x(), scene.wall_temperature_c, kWall);
  if (d.z() < -1e-12) consider((scene.ground_z_m - origin.z()) / d.z(), scene.ground_temperature_c, kGround);
  return best;
}

camera::CameraIntrinsics test_camera() {
  return camera::intrinsics_from_field_of_view(640, 512, 88.5, 73.2, {-0.30, 0.12, 1e-3, -5e-4, -0.02});
}

Eigen::Isometry3d test_T_cam_lidar(const Eigen::Vector3d& camera_in_lidar_m) {
  // As sim::default_rig(): optical axes (z forward, x right, y down) with a 0.4 / -0.6 / 0.8 deg mount error.
  Eigen::Matrix3d optical_from_lidar;
  optical_from_lidar << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  const Eigen::Matrix3d mount = (Eigen::AngleAxisd(0.8 * kDeg, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(-0.6 * kDeg, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(0.4 * kDeg, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  Eigen::Isometry3d T_lidar_cam = Eigen::Isometry3d::Identity();
  T_lidar_cam.linear() = mount * optical_from_lidar.transpose();
  T_lidar_cam.translation() = camera_in_lidar_m;
  return T_lidar_cam.inverse();
}

cv::Mat1f render_thermal(const SyntheticScene& scene, const camera::CameraIntrinsics& intrinsics,
                         const Eigen::Isometry3d& T_cam_lidar, int supersample, double netd_k, std::uint32_t seed) {
  const camera::PinholeCamera camera(intrinsics);
  const int w = intrinsics.width_px, h = intrinsics.height_px;
  // Rays through the pixel corners; sub-pixel rays interpolate between them (the distortion is smooth on a
  // pixel's scale, so this is exact far below the sub-pixel spacing).
  std::vector<Eigen::Vector3d> corners(static_cast<std::size_t>((w + 1) * (h + 1)));
  for (int v = 0; v <= h; ++v) {
    for (int u = 0; u <= w; ++u) {
      corners[static_cast<std::size_t>(v * (w + 1) + u)] = *camera.unproject({u - 0.5, v - 0.5});
    }
  }
  const Eigen::Isometry3d T_lidar_cam = T_cam_lidar.inverse();
  const Eigen::Vector3d origin = T_lidar_cam.translation();
  // What the corner rays see: a pixel whose four corners see the same plane shows only that plane (the
  // scene has no detail smaller than a pixel), so only the others need the sub-pixel rays.
  constexpr int kSky = -3;
  std::vector<int> corner_surface(corners.size());
  std::vector<double> corner_temperature(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto hit = cast_ray(scene, origin, T_lidar_cam.linear() * corners[i].normalized());
    corner_surface[i] = hit ? hit->surface : kSky;
    corner_temperature[i] = hit ? hit->temperature_c : scene.sky_temperature_c;
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  cv::Mat1f image(h, w);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const auto i00 = static_cast<std::size_t>(v * (w + 1) + u), i10 = i00 + 1;
      const auto i01 = static_cast<std::size_t>((v + 1) * (w + 1) + u), i11 = i01 + 1;
      const Eigen::Vector3d& c00 = corners[i00];
      const Eigen::Vector3d& c10 = corners[i10];
      const Eigen::Vector3d& c01 = corners[i01];
      const Eigen::Vector3d& c11 = corners[i11];
      const double pixel_noise = netd_k > 0 ? netd_k * noise(rng) : 0;
      const int s0 = corner_surface[i00];
      if (s0 == corner_surface[i10] && s0 == corner_surface[i01] && s0 == corner_surface[i11]) {
        image(v, u) = static_cast<float>(corner_temperature[i00] + pixel_noise);
        continue;
      }
      double sum = 0;
      for (int j = 0; j < supersample; ++j) {
        for (int i = 0; i < supersample; ++i) {
          const double a = (i + 0.5) / supersample, b = (j + 0.5) / supersample;
          const Eigen::Vector3d ray =
              ((1 - a) * (1 - b) * c00 + a * (1 - b) * c10 + (1 - a) * b * c01 + a * b * c11).normalized();
          const auto hit = cast_ray(scene, origin, T_lidar_cam.linear() * ray);
          sum += hit ? hit->temperature_c : scene.sky_temperature_c;
        }
      }
      image(v, u) = static_cast<float>(sum / (supersample * supersample) + pixel_noise);
    }
  }
  return image;
}

LidarEdges scene_edges(const SyntheticScene& scene, const Eigen::Isometry3d& T_cam_lidar, double spacing_m,
                       bool only_vertical) {
  LidarEdges edges;
  const Eigen::Vector3d camera_origin = T_cam_lidar.inverse().translation();
  auto visible_from = [&](const Eigen::Vector3d& eye, const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - eye;
    const auto hit = cast_ray(scene, eye, d.normalized());
    return hit && hit->range_m >= d.norm() - 0.01;
  };
  for (std::size_t b = 0; b < scene.boxes.size(); ++b) {
    const SceneBox& box = scene.boxes[b];
    const Eigen::Matrix3d r = box.pose.linear();
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      for (int si : {-1, 1}) {
        for (int sj : {-1, 1}) {
          const Eigen::Vector3d na = r.col(i) * si, nb = r.col(j) * sj;
          const Eigen::Vector3d ca = box.pose * Eigen::Vector3d(Eigen::Vector3d::Unit(i) * si * box.half_m(i));
          const Eigen::Vector3d cb = box.pose * Eigen::Vector3d(Eigen::Vector3d::Unit(j) * sj * box.half_m(j));
          // Both faces seen from both sensors at less than ~75 deg incidence: a face seen edge-on carries
          // too few LiDAR points for a plane fit, and shows as a strip too thin to separate from the
          // silhouette behind it in the thermal image.
          auto seen = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& c) {
            return n.dot((-c).normalized()) > 0.25 && n.dot((camera_origin - c).normalized()) > 0.25;
          };
          const bool faces_sensor = seen(na, ca) && seen(nb, cb);
          const Eigen::Vector3d direction = r.col(k);
          if (!faces_sensor || (only_vertical && std::abs(direction.z()) < 0.99)) continue;
          Eigen::Vector3d corner_local = Eigen::Vector3d::Zero();
          corner_local(i) = si * box.half_m(i);
          corner_local(j) = sj * box.half_m(j);
          LidarEdgeLine line;
          line.normal_a = na;
          line.normal_b = nb;
          line.angle_between_planes_deg = 90;
          line.plane_a = static_cast<std::uint32_t>(6 * b + 2 * i + (si > 0));
          line.plane_b = static_cast<std::uint32_t>(6 * b + 2 * j + (sj > 0));
          const double half = box.half_m(k) - 0.05;  // keep off the corners
          std::size_t added = 0;
          for (double s = -half; s <= half; s += spacing_m) {
            Eigen::Vector3d local = corner_local;
            local(k) = s;
            const Eigen::Vector3d p = box.pose * local;
            if (!visible_from(Eigen::Vector3d::Zero(), p) || !visible_from(camera_origin, p)) continue;
            edges.points.push_back({p, direction, static_cast<std::uint32_t>(edges.lines.size())});
            if (added == 0) line.start_m = p;
            line.end_m = p;
            ++added;
          }
          if (added > 0) edges.lines.push_back(line);
        }
      }
    }
  }
  edges.plane_count = 6 * scene.boxes.size();
  return edges;
}

void add_lidar_noise(LidarEdges& edges, double bearing_sigma_rad, double range_sigma_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (auto& point : edges.points) {
    const double d = point.point_m.norm();
    const Eigen::Vector3d w = point.point_m / d;
    // Any tangent basis will do for isotropic bearing noise.
    const Eigen::Vector3d n1 = w.unitOrthogonal(), n2 = w.cross(n1);
    const Eigen::Vector3d axis = bearing_sigma_rad * (normal(rng) * n1 + normal(rng) * n2);
    const double angle = axis.norm();
    const Eigen::Vector3d w_noisy = angle > 0 ? Eigen::AngleAxisd(angle, axis / angle) * w : w;
    point.point_m = (d + range_sigma_m * normal(rng)) * w_noisy;
  }
}

std::vector<Eigen::Vector3f> scene_cloud(const SyntheticScene& scene, double step_deg) {
  std::vector<Eigen::Vector3f> cloud;
  for (double elevation = -40; elevation <= 40; elevation += step_deg) {
    for (double azimuth = -50; azimuth <= 50; azimuth += step_deg) {
      const Eigen::Vector3d d(std::cos(elevation * kDeg) * std::cos(azimuth * kDeg),
                              std::cos(elevation * kDeg) * std::sin(azimuth * kDeg), std::sin(elevation * kDeg));
      if (const auto hit = cast_ray(scene, Eigen::Vector3d::Zero(), d)) {
        cloud.push_back((hit->range_m * d).cast<float>());
      }
    }
  }
  return cloud;
}

Eigen::Isometry3d perturbed(const Eigen::Isometry3d& T, double angle_deg, double translation_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  const Eigen::Vector3d direction = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  Eigen::Matrix<double, 6, 1> delta;
  delta << axis * angle_deg * kDeg, direction * translation_m;
  return apply_left_perturbation(delta, T);
}

}  // namespace thermolio::calib::test

namespace thermolio::calib::test {

const DefaultView& default_view() {
  static const DefaultView view = [] {
    DefaultView v;
    v.scene = calibration_scene();
    v.intrinsics = test_camera();
    v.T_cam_lidar = test_T_cam_lidar();
    v.temperature_c = render_thermal(v.scene, v.intrinsics, v.T_cam_lidar, 4, 0.01, 7);
    v.lidar_edges = scene_edges(v.scene, v.T_cam_lidar, 0.04);
    return v;
  }();
  return view;
}

}  // namespace thermolio::calib::test
