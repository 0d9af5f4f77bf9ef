#include "common/fusion/FrameFusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace thermolio::fusion {
namespace {

constexpr float kNoDepth = std::numeric_limits<float>::infinity();

bool is_rigid(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

// Sliding minimum over [i - n, i + n] along one line of `count` values with `stride`.
void min_filter_line(const float* in, float* out, int count, int stride, int n) {
  for (int i = 0; i < count; ++i) {
    const int lo = std::max(0, i - n), hi = std::min(count - 1, i + n);
    float m = kNoDepth;
    for (int j = lo; j <= hi; ++j) m = std::min(m, in[j * stride]);
    out[i * stride] = m;
  }
}

}  // namespace

FrameFusion::FrameFusion(const camera::PinholeCamera& camera, const radiometry::RadiometricModel& radiometry,
                         const Eigen::Isometry3d& T_cam_body, FusionConfig config)
    : camera_(camera),
      radiometry_(radiometry),
      T_cam_body_(T_cam_body),
      config_((config.validate(), config)),
      projector_(camera_),
      weights_(config_) {
  if (!is_rigid(T_cam_body_)) {
    throw std::invalid_argument(
        "FrameFusion: T_cam_body must be finite with a rotation (orthonormal, det +1)");
  }
  const int cell = config_.zbuffer_cell_px;
  pad_cells_ = config_.zbuffer_dilate_cells;
  grid_width_ = (camera_.width_px() + cell - 1) / cell + 2 * pad_cells_;
  grid_height_ = (camera_.height_px() + cell - 1) / cell + 2 * pad_cells_;
  inverse_cell_px_ = 1.0f / static_cast<float>(cell);
  const double f_px = std::min(camera_.intrinsics().fx_px, camera_.intrinsics().fy_px);
  slope_px_per_depth_ = (config_.zbuffer_dilate_cells + 1) * cell / f_px;
  const double max_incidence_rad = config_.max_incidence_deg * std::numbers::pi / 180.0;
  max_tan_incidence_ = config_.max_incidence_deg >= 89.0 ? std::tan(89.0 * std::numbers::pi / 180.0)
                                                         : std::tan(max_incidence_rad);

  // DN range inside which the radiometric model can give an object temperature (the inverse of its check):
  // DN outside are rejected without calling it (no exception per saturated pixel).
  const auto& table = radiometry_.table();
  const auto radiance_of = [&](double temperature_c, const char* field) {
    try {
      return table.radiance_w_m2_sr(temperature_c);
    } catch (const std::out_of_range&) {
      throw std::invalid_argument(std::string("FusionConfig.") + field + " " + std::to_string(temperature_c) +
                                  " degC is outside the radiometric model's table " +
                                  std::to_string(table.min_temperature_c()) + " .. " +
                                  std::to_string(table.max_temperature_c()) + " degC");
    }
  };
  const double eps = config_.emissivity;
  double lowest_reflected = 0.0, highest_reflected = 0.0;
  if (eps < 1.0) {
    lowest_reflected = highest_reflected = radiance_of(config_.reflected_temperature_c, "reflected_temperature_c");
    if (config_.reflect_sky_on_upward_surfaces) {
      const double sky = radiance_of(config_.sky_temperature_c, "sky_temperature_c");
      lowest_reflected = std::min(lowest_reflected, sky);
      highest_reflected = std::max(highest_reflected, sky);
    }
  }
  dn_lowest_ =
      radiometry_.dn_from_radiance(eps * table.min_radiance_w_m2_sr() + (1.0 - eps) * highest_reflected);
  dn_highest_ =
      radiometry_.dn_from_radiance(eps * table.max_radiance_w_m2_sr() + (1.0 - eps) * lowest_reflected);
  edge_step_dn_ = config_.edge_guard_step_k * eps * radiometry_.dn_per_kelvin(config_.reflected_temperature_c);

  const std::size_t cells = static_cast<std::size_t>(grid_width_) * static_cast<std::size_t>(grid_height_);
  scratch_.cell_min_m.assign(cells, kNoDepth);
  scratch_.row_min_m.assign(cells, kNoDepth);
  scratch_.window_min_m.assign(cells, kNoDepth);
}

FrameFusionStats FrameFusion::fuse(const ThermalImageView& frame, const Eigen::Isometry3d& T_world_body,
                                   double angular_rate_rad_s, std::span<const Eigen::Vector3f> world_points,
                                   std::span<const Eigen::Vector3f> normals, std::span<const uint8_t> paint,
                                   std::vector<Observation>& out) const {
  const int width = camera_.width_px(), height = camera_.height_px();
  if (frame.width_px != width || frame.height_px != height) {
    throw std::invalid_argument("FrameFusion::fuse: frame is " + std::to_string(frame.width_px) + "x" +
                                std::to_string(frame.height_px) + " px, the camera " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  if (frame.dn == nullptr) throw std::invalid_argument("FrameFusion::fuse: frame has no pixels (dn is null)");
  const std::size_t n = world_points.size();
  if (paint.size() != n) {
    throw std::invalid_argument("FrameFusion::fuse: paint has " + std::to_string(paint.size()) +
                                " flags for " + std::to_string(n) + " points");
  }
  if (!normals.empty() && normals.size() != n) {
    throw std::invalid_argument("FrameFusion::fuse: normals has " + std::to_string(normals.size()) +
                                " entries for " + std::to_string(n) + " points (give 0 or one per point)");
  }
  if (n > std::numeric_limits<uint32_t>::max()) {
    throw std::invalid_argument("FrameFusion::fuse: " + std::to_string(n) + " points exceed 2^32");
  }
  if (!T_world_body.matrix().allFinite()) {
    throw std::invalid_argument("FrameFusion::fuse: T_world_body is not finite");
  }

  FrameFusionStats stats;
  Scratch& s = scratch_;
  s.candidates.clear();
  if (s.candidates.capacity() < n) s.candidates.reserve(n);
  std::fill(s.cell_min_m.begin(), s.cell_min_m.end(), kNoDepth);

  // T_cam_world = T_cam_body * T_world_body^-1; the camera centre in the world for the view rays.
  const Eigen::Isometry3d T_cam_world = T_cam_body_ * T_world_body.inverse();
  const Eigen::Vector3d camera_centre_world = T_cam_world.inverse().translation();
  const Eigen::Matrix3d R = T_cam_world.linear();
  const Eigen::Vector3d t = T_cam_world.translation();
  const double r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2), r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2),
               r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2), t0 = t(0), t1 = t(1), t2 = t(2);
  const double grid_w = grid_width_, grid_h = grid_height_, pad = pad_cells_;
  const double inverse_cell = inverse_cell_px_;
  float* const cell_min = s.cell_min_m.data();

  // Pass 1: every point into the z-buffer; the painted ones inside the image become candidates.
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = world_points[i];
    const double px = p.x(), py = p.y(), pz = p.z();
    const double x = r00 * px + r01 * py + r02 * pz + t0;
    const double y = r10 * px + r11 * py + r12 * pz + t1;
    const double z = r20 * px + r21 * py + r22 * pz + t2;
    const bool painted = paint[i] != 0;
    stats.candidates += painted;
    double u = 0, v = 0;
    if (!projector_.project_unbounded(x, y, z, u, v)) {
      stats.behind_or_outside += painted;
      continue;
    }
    const double gx = std::floor((u + 0.5) * inverse_cell) + pad;
    const double gy = std::floor((v + 0.5) * inverse_cell) + pad;
    if (!(gx >= 0.0 && gx < grid_w && gy >= 0.0 && gy < grid_h)) {
      stats.behind_or_outside += painted;
      continue;
    }
    const uint32_t cell =
        static_cast<uint32_t>(gy) * static_cast<uint32_t>(grid_width_) + static_cast<uint32_t>(gx);
    const float depth = static_cast<float>(z);
    ++stats.zbuffer_points;
    if (depth < cell_min[cell]) cell_min[cell] = depth;
    if (!painted) continue;
    if (!projector_.in_image(u, v)) {
      ++stats.behind_or_outside;
      continue;
    }
    s.candidates.push_back({static_cast<uint32_t>(i), static_cast<float>(u), static_cast<float>(v), depth,
                            static_cast<float>(std::sqrt(x * x + y * y + z * z)), cell});
  }

  // Nearest depth over (2n+1)^2 cells: separable min filter.
  const int dilate = config_.zbuffer_dilate_cells;
  const float* window_min = cell_min;
  if (dilate > 0 && !s.candidates.empty()) {
    for (int gy = 0; gy < grid_height_; ++gy) {
      min_filter_line(cell_min + gy * grid_width_, s.row_min_m.data() + gy * grid_width_, grid_width_, 1,
                      dilate);
    }
    for (int gx = 0; gx < grid_width_; ++gx) {
      min_filter_line(s.row_min_m.data() + gx, s.window_min_m.data() + gx, grid_height_, grid_width_, dilate);
    }
    window_min = s.window_min_m.data();
  }

  // Pass 2: visibility, weight, bilinear DN, temperature.
  const double tolerance_m = config_.occlusion_tolerance_m;
  const double tolerance_relative = config_.occlusion_tolerance_relative;
  const double blur = weights_.blur(angular_rate_rad_s);
  const double emissivity = config_.emissivity, surroundings_c = config_.reflected_temperature_c;
  const bool sky_on_upward = config_.reflect_sky_on_upward_surfaces;
  const double sky_c = config_.sky_temperature_c;
  const int guard = config_.edge_guard_px;
  const int guard_step_dn = static_cast<int>(std::lround(edge_step_dn_));
  const bool have_normals = !normals.empty();
  const uint16_t* const dn = frame.dn;
  const double max_u = width - 0.5, max_v = height - 0.5;
  // No out.reserve(): callers that append frame after frame keep push_back's geometric growth.
  for (const Candidate& c : s.candidates) {
    const double depth = c.depth_m;
    double incidence_cos = 1.0;
    double reflected_c = surroundings_c;
    double tolerance = tolerance_m + tolerance_relative * depth;
    if (have_normals) {
      const Eigen::Vector3f& normal = normals[c.index];
      if (normal.squaredNorm() > 0.25f) {
        const Eigen::Vector3f& p = world_points[c.index];
        const double dx = camera_centre_world.x() - p.x(), dy = camera_centre_world.y() - p.y(),
                     dz = camera_centre_world.z() - p.z();
        const double dot = normal.x() * dx + normal.y() * dy + normal.z() * dz;
        const double range = std::sqrt(dx * dx + dy * dy + dz * dz);
        incidence_cos = range > 0.0 ? std::min(1.0, std::abs(dot) / (range * normal.norm())) : 1.0;
        const double sine = std::sqrt(std::max(0.0, 1.0 - incidence_cos * incidence_cos));
        const double tan_incidence =
            incidence_cos > 0.0 ? std::min(max_tan_incidence_, sine / incidence_cos) : max_tan_incidence_;
        tolerance += slope_px_per_depth_ * depth * tan_incidence;
        // Facing up (normals are oriented towards the rig, so an underside faces down): mirrors the sky.
        if (sky_on_upward && normal.z() > 0.5f * normal.norm()) reflected_c = sky_c;
      }
    }
    if (depth > window_min[c.cell] + tolerance) {
      ++stats.occluded;
      continue;
    }
    const double u = c.u_px, v = c.v_px;
    const double border_px = std::min(std::min(u + 0.5, max_u - u), std::min(v + 0.5, max_v - v));
    const double weight =
        weights_.incidence(incidence_cos) * weights_.range(c.range_m) * weights_.border(border_px) * blur;
    const int x0 = static_cast<int>(std::floor(u)), y0 = static_cast<int>(std::floor(v));
    if (!(weight > 0.0) || x0 < 0 || y0 < 0 || x0 + 1 >= width || y0 + 1 >= height) {
      ++stats.rejected_weight;
      continue;
    }
    if (guard > 0) {
      // The neighbourhood, clipped to the image: its DN span against the step limit.
      const int gx0 = std::max(0, x0 - guard + 1), gx1 = std::min(width - 1, x0 + guard);
      const int gy0 = std::max(0, y0 - guard + 1), gy1 = std::min(height - 1, y0 + guard);
      int lo = 65535, hi = 0;
      for (int gy = gy0; gy <= gy1; ++gy) {
        const uint16_t* row = dn + static_cast<std::size_t>(gy) * static_cast<std::size_t>(width);
        for (int gx = gx0; gx <= gx1; ++gx) {
          lo = std::min(lo, int(row[gx]));
          hi = std::max(hi, int(row[gx]));
        }
      }
      if (hi - lo > guard_step_dn) {
        ++stats.beside_edge;
        continue;
      }
    }
    const double fx = u - x0, fy = v - y0;
    const uint16_t* row0 = dn + static_cast<std::size_t>(y0) * static_cast<std::size_t>(width) + x0;
    const uint16_t* row1 = row0 + width;
    const double top = row0[0] + fx * (row0[1] - row0[0]);
    const double bottom = row1[0] + fx * (row1[1] - row1[0]);
    const double sample_dn = top + fy * (bottom - top);
    // Far outside the model's range: reject without the exception; at the edge the model decides.
    if (sample_dn < dn_lowest_ - 1e-3 || sample_dn > dn_highest_ + 1e-3) {
      ++stats.rejected_radiometry;
      continue;
    }
    double temperature_c = 0.0;
    try {
      temperature_c = radiometry_.object_temperature_from_dn(sample_dn, emissivity, reflected_c);
    } catch (const std::out_of_range&) {
      ++stats.rejected_radiometry;
      continue;
    }
    out.push_back({c.index, static_cast<float>(temperature_c), static_cast<float>(weight)});
    ++stats.observed;
  }
  return stats;
}

}  // namespace thermolio::fusion
