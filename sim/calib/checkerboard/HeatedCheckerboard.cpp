#include "sim/calib/checkerboard/HeatedCheckerboard.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace thermolio::sim {

void validate(const HeatedCheckerboardConfig& c, const std::string& where) {
  config::validate_keys(c, where);
}

namespace {

ThermalImagerConfig sized(ThermalImagerConfig imager, const camera::CameraIntrinsics& camera) {
  imager.width_px = camera.width_px;
  imager.height_px = camera.height_px;
  return imager;
}

// Separable Gaussian blur of a row-major image in place, edges clamped.
void gaussian_blur(std::vector<double>& image, int width, int height, double sigma_px) {
  if (sigma_px <= 0.0) return;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_px));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) {
    kernel[static_cast<std::size_t>(i + radius)] = std::exp(-0.5 * i * i / (sigma_px * sigma_px));
    sum += kernel[static_cast<std::size_t>(i + radius)];
  }
  for (double& k : kernel) k /= sum;
  std::vector<double> line;
  auto at = [](int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); };
  for (int v = 0; v < height; ++v) {  // rows
    double* row = image.data() + static_cast<std::size_t>(v) * width;
    line.assign(row, row + width);
    for (int u = 0; u < width; ++u) {
      double acc = 0.0;
      for (int i = -radius; i <= radius; ++i)
        acc +=
            kernel[static_cast<std::size_t>(i + radius)] * line[static_cast<std::size_t>(at(u + i, width))];
      row[u] = acc;
    }
  }
  line.resize(static_cast<std::size_t>(height));
  for (int u = 0; u < width; ++u) {  // columns
    for (int v = 0; v < height; ++v)
      line[static_cast<std::size_t>(v)] = image[static_cast<std::size_t>(v) * width + u];
    for (int v = 0; v < height; ++v) {
      double acc = 0.0;
      for (int i = -radius; i <= radius; ++i)
        acc +=
            kernel[static_cast<std::size_t>(i + radius)] * line[static_cast<std::size_t>(at(v + i, height))];
      image[static_cast<std::size_t>(v) * width + u] = acc;
    }
  }
}

const HeatedCheckerboardConfig& validated(const HeatedCheckerboardConfig& c) {
  validate(c);
  return c;
}

}  // namespace

HeatedCheckerboardRenderer::HeatedCheckerboardRenderer(const HeatedCheckerboardConfig& board,
                                                       const camera::CameraIntrinsics& true_camera,
                                                       ThermalImagerConfig imager)
    : board_(validated(board)), camera_(true_camera), imager_(sized(std::move(imager), true_camera)) {
  // Normalised coordinates (x/z, y/z) of the pixel corners: exact (PinholeCamera::unproject) on every
  // second corner row and column, bilinear in between (the undistortion's curvature makes that error
  // ~1e-3 px, far below the detector's noise), which quarters the Newton solves.
  const int w = camera_.width_px(), h = camera_.height_px();
  const int cw = w + 1, ch = h + 1;
  corner_xy_.assign(static_cast<std::size_t>(cw) * ch * 2, 0.0);
  auto exact = [&](int u, int v) {
    const Eigen::Vector2d corner(u - 0.5, v - 0.5);
    const auto ray = camera_.unproject(corner);
    if (!ray || !(ray->z() > 0.0)) {
      throw std::invalid_argument(
          "HeatedCheckerboardRenderer: the camera model has no ray through the pixel corner (" +
          std::to_string(corner.x()) + ", " + std::to_string(corner.y()) + ")");
    }
    double* xy = corner_xy_.data() + 2 * (static_cast<std::size_t>(v) * cw + u);
    xy[0] = ray->x() / ray->z();
    xy[1] = ray->y() / ray->z();
  };
  auto grid = [](int size) {
    std::vector<int> nodes;
    for (int i = 0; i < size - 1; i += 2) nodes.push_back(i);
    nodes.push_back(size - 1);
    return nodes;
  };
  const std::vector<int> us = grid(cw), vs = grid(ch);
  for (int v : vs) {
    for (int u : us) exact(u, v);
  }
  auto lerp = [&](std::size_t a, std::size_t b, std::size_t out, double t) {
    for (int c = 0; c < 2; ++c)
      corner_xy_[2 * out + c] = (1.0 - t) * corner_xy_[2 * a + c] + t * corner_xy_[2 * b + c];
  };
  for (int v : vs) {  // along the exact rows
    for (std::size_t k = 0; k + 1 < us.size(); ++k) {
      for (int u = us[k] + 1; u < us[k + 1]; ++u) {
        const std::size_t row = static_cast<std::size_t>(v) * cw;
        lerp(row + us[k], row + us[k + 1], row + u, double(u - us[k]) / (us[k + 1] - us[k]));
      }
    }
  }
  for (std::size_t k = 0; k + 1 < vs.size(); ++k) {  // then every column between the exact rows
    for (int v = vs[k] + 1; v < vs[k + 1]; ++v) {
      const double t = double(v - vs[k]) / (vs[k + 1] - vs[k]);
      for (int u = 0; u < cw; ++u) {
        lerp(static_cast<std::size_t>(vs[k]) * cw + u, static_cast<std::size_t>(vs[k + 1]) * cw + u,
             static_cast<std::size_t>(v) * cw + u, t);
      }
    }
  }
  const auto& table = imager_.truth_model().table();
  background_radiance_ = table.radiance_w_m2_sr(board_.background_temperature_c);
  const double reflected =
      (1.0 - board_.board_emissivity) * table.radiance_w_m2_sr(board_.reflected_temperature_c);
  cold_radiance_ = board_.board_emissivity * table.radiance_w_m2_sr(board_.cold_temperature_c) + reflected;
  warm_radiance_ = board_.board_emissivity * table.radiance_w_m2_sr(board_.warm_temperature_c) + reflected;
  warm_radiance_per_m_ = board_.board_emissivity *
                         table.radiance_derivative_w_m2_sr_k(board_.warm_temperature_c) *
                         board_.warm_gradient_k_per_m;
}

std::vector<Eigen::Vector3d> HeatedCheckerboardRenderer::inner_corners_board() const {
  std::vector<Eigen::Vector3d> corners;
  for (int r = 0; r < inner_corners_rows(); ++r) {
    for (int c = 0; c < inner_corners_cols(); ++c)
      corners.emplace_back(c * board_.square_m, r * board_.square_m, 0.0);
  }
  return corners;
}

std::vector<Eigen::Vector3d> HeatedCheckerboardRenderer::outline_board(int per_side) const {
  const double s = board_.square_m, m = board_.margin_m;
  const double x0 = -s - m, x1 = (board_.squares_cols - 1) * s + m;
  const double y0 = -s - m, y1 = (board_.squares_rows - 1) * s + m;
  const Eigen::Vector3d a(x0, y0, 0), b(x1, y0, 0), c(x1, y1, 0), d(x0, y1, 0);
  std::vector<Eigen::Vector3d> points;
  for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, d}, std::pair{d, a}}) {
    for (int k = 0; k < per_side; ++k)
      points.push_back(from + (to - from) * (static_cast<double>(k) / per_side));
  }
  return points;
}

Eigen::Vector3d HeatedCheckerboardRenderer::centre_board() const {
  return {0.5 * (board_.squares_cols - 2) * board_.square_m,
          0.5 * (board_.squares_rows - 2) * board_.square_m, 0.0};
}

int HeatedCheckerboardRenderer::material_code(double x, double y) const {
  const double s = board_.square_m, m = board_.margin_m;
  if (x < -s - m || y < -s - m || x > (board_.squares_cols - 1) * s + m ||
      y > (board_.squares_rows - 1) * s + m) {
    return -1;
  }
  const int i = static_cast<int>(std::floor(x / s)) + 1;
  const int j = static_cast<int>(std::floor(y / s)) + 1;
  if (i < 0 || j < 0 || i >= board_.squares_cols || j >= board_.squares_rows) return 0;
  return 1 + j * board_.squares_cols + i;
}

double HeatedCheckerboardRenderer::observed_radiance(double x, double y) const {
  const int code = material_code(x, y);
  if (code < 0) return background_radiance_;
  if (code == 0) return cold_radiance_;  // the frame
  const int i = (code - 1) % board_.squares_cols, j = (code - 1) / board_.squares_cols;
  if ((i + j) % 2 != 0) return cold_radiance_;
  // The heater's gradient, linear in radiance along x (over its ~0.5 K the Planck curve is straight to
  // 1e-4 of it).
  return warm_radiance_ + warm_radiance_per_m_ * x;
}

CheckerboardFrame HeatedCheckerboardRenderer::render(const Eigen::Isometry3d& T_cam_board, double time_s) {
  // Plain scalar loops: this runs over every pixel corner and, at the edges, 256 points per pixel, and must
  // stay fast in unoptimised (sanitizer) builds too.
  const int w = camera_.width_px(), h = camera_.height_px();
  const int cw = w + 1;
  const Eigen::Matrix3d R = T_cam_board.linear();
  const Eigen::Vector3d t = T_cam_board.translation();
  const double nx = R(0, 2), ny = R(1, 2), nz = R(2, 2);
  const double ax = R(0, 0), ay = R(1, 0), az = R(2, 0);  // board x axis in the camera frame
  const double bx = R(0, 1), by = R(1, 1), bz = R(2, 1);  // board y axis
  const double tx = t.x(), ty = t.y(), tz = t.z();
  const double plane_offset = nx * tx + ny * ty + nz * tz;  // n . p = n . t on the board plane
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Board coordinates of every pixel corner; NaN where the ray misses the plane (parallel or behind).
  const std::size_t corners = corner_xy_.size() / 2;
  std::vector<double> board_xy(2 * corners);
  for (std::size_t k = 0; k < corners; ++k) {
    const double dx = corner_xy_[2 * k], dy = corner_xy_[2 * k + 1];  // ray (dx, dy, 1)
    const double denominator = nx * dx + ny * dy + nz;
    const double range = std::abs(denominator) > 1e-12 ? plane_offset / denominator : -1.0;
    if (range <= 0.0) {
      board_xy[2 * k] = board_xy[2 * k + 1] = nan;
      continue;
    }
    const double px = range * dx - tx, py = range * dy - ty, pz = range - tz;
    board_xy[2 * k] = ax * px + ay * py + az * pz;
    board_xy[2 * k + 1] = bx * px + by * py + bz * pz;
  }
  const int n = board_.edge_supersampling;
  const double inverse_samples = 1.0 / (n * n);
  std::vector<double> mean_radiance(imager_.pixel_count());
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double* c00 = board_xy.data() + 2 * (static_cast<std::size_t>(v) * cw + u);
      const double* c10 = c00 + 2;
      const double* c01 = c00 + 2 * cw;
      const double* c11 = c01 + 2;
      double& out = mean_radiance[static_cast<std::size_t>(v) * w + u];
      if (std::isnan(c00[0]) || std::isnan(c10[0]) || std::isnan(c01[0]) || std::isnan(c11[0])) {
        out = background_radiance_;  // at the board's horizon: the wall
        continue;
      }
      const int code = material_code(c00[0], c00[1]);
      if (code == material_code(c10[0], c10[1]) && code == material_code(c01[0], c01[1]) &&
          code == material_code(c11[0], c11[1])) {
        // One material over the whole footprint: its value at the centre (the warm gradient is linear).
        out = observed_radiance(0.25 * (c00[0] + c10[0] + c01[0] + c11[0]),
                                0.25 * (c00[1] + c10[1] + c01[1] + c11[1]));
        continue;
      }
      double sum = 0.0;
      for (int j = 0; j < n; ++j) {
        const double b = (j + 0.5) / n;
        const double lx = (1.0 - b) * c00[0] + b * c01[0], ly = (1.0 - b) * c00[1] + b * c01[1];
        const double rx = (1.0 - b) * c10[0] + b * c11[0], ry = (1.0 - b) * c10[1] + b * c11[1];
        for (int i = 0; i < n; ++i) {
          const double a = (i + 0.5) / n;
          sum += observed_radiance((1.0 - a) * lx + a * rx, (1.0 - a) * ly + a * ry);
        }
      }
      out = sum * inverse_samples;
    }
  }
  gaussian_blur(mean_radiance, w, h, board_.optics_blur_sigma_px);
  const auto& table = imager_.truth_model().table();
  std::vector<SceneSample> scene(mean_radiance.size());
  double last_radiance = nan, last_temperature_c = 0.0;  // most neighbours share a value: one inversion
  for (std::size_t p = 0; p < scene.size(); ++p) {
    if (mean_radiance[p] != last_radiance) {
      last_radiance = mean_radiance[p];
      last_temperature_c = table.temperature_c_from_radiance(last_radiance);
    }
    scene[p] = SceneSample{last_temperature_c, 1.0, last_temperature_c};
  }
  CheckerboardFrame frame;
  frame.width_px = camera_.width_px();
  frame.height_px = camera_.height_px();
  frame.dn = imager_.render(scene, time_s);
  for (const Eigen::Vector3d& corner : inner_corners_board()) {
    frame.true_corners_px.push_back(camera_.project(T_cam_board * corner));
  }
  return frame;
}

}  // namespace thermolio::sim
