#include "sim/calib/checkerboard/HeatedCheckerboard.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace thermolio::sim {

void validate(const HeatedCheckerboardConfig& c) {
  auto fail = [](const char* field, const std::string& why) {
    throw std::invalid_argument(std::string("HeatedCheckerboardConfig.") + field + " " + why);
  };
  if (c.squares_cols < 4) fail("squares_cols", "must be >= 4, got " + std::to_string(c.squares_cols));
  if (c.squares_rows < 4) fail("squares_rows", "must be >= 4, got " + std::to_string(c.squares_rows));
  if (!std::isfinite(c.square_m) || c.square_m <= 0.0) fail("square_m", "must be positive");
  if (!std::isfinite(c.margin_m) || c.margin_m < 0.0) fail("margin_m", "must be >= 0");
  if (!std::isfinite(c.warm_temperature_c)) fail("warm_temperature_c", "must be finite");
  if (!std::isfinite(c.cold_temperature_c)) fail("cold_temperature_c", "must be finite");
  if (!std::isfinite(c.warm_gradient_k_per_m)) fail("warm_gradient_k_per_m", "must be finite");
  if (!(c.board_emissivity > 0.0 && c.board_emissivity <= 1.0)) fail("board_emissivity", "must be in (0, 1]");
  if (!std::isfinite(c.reflected_temperature_c)) fail("reflected_temperature_c", "must be finite");
  if (!std::isfinite(c.background_temperature_c)) fail("background_temperature_c", "must be finite");
  if (c.edge_supersampling < 1 || c.edge_supersampling > 64) {
    fail("edge_supersampling", "must be in [1, 64], got " + std::to_string(c.edge_supersampling));
  }
  if (!std::isfinite(c.optics_blur_sigma_px) || c.optics_blur_sigma_px < 0.0 || c.optics_blur_sigma_px > 5.0) {
    fail("optics_blur_sigma_px", "must be in [0, 5], got " + std::to_string(c.optics_blur_sigma_px));
  }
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
      for (int i = -radius; i <= radius; ++i) acc += kernel[static_cast<std::size_t>(i + radius)] * line[static_cast<std::size_t>(at(u + i, width))];
      row[u] = acc;
    }
  }
  line.resize(static_cast<std::size_t>(height));
  for (int u = 0; u < width; ++u) {  // columns
    for (int v = 0; v < height; ++v) line[static_cast<std::size_t>(v)] = image[static_cast<std::size_t>(v) * width + u];
    for (int v = 0; v < height; ++v) {
      double acc = 0.0;
      for (int i = -radius; i <= radius; ++i) acc += kernel[static_cast<std::size_t>(i + radius)] * line[static_cast<std::size_t>(at(v + i, height))];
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
  const int w = camera_.width_px(), h = camera_.height_px();
  corner_rays_.reserve(static_cast<std::size_t>(w + 1) * (h + 1));
  for (int v = 0; v <= h; ++v) {
    for (int u = 0; u <= w; ++u) {
      const Eigen::Vector2d corner(u - 0.5, v - 0.5);
      const auto ray = camera_.unproject(corner);
      if (!ray) {
        throw std::invalid_argument("HeatedCheckerboardRenderer: the camera model has no ray through the pixel corner (" +
                                    std::to_string(corner.x()) + ", " + std::to_string(corner.y()) + ")");
      }
      corner_rays_.push_back(*ray);
    }
  }
  const auto& table = imager_.truth_model().table();
  background_radiance_ = table.radiance_w_m2_sr(board_.background_temperature_c);
  const double reflected = (1.0 - board_.board_emissivity) * table.radiance_w_m2_sr(board_.reflected_temperature_c);
  cold_radiance_ = board_.board_emissivity * table.radiance_w_m2_sr(board_.cold_temperature_c) + reflected;
}

std::vector<Eigen::Vector3d> HeatedCheckerboardRenderer::inner_corners_board() const {
  std::vector<Eigen::Vector3d> corners;
  for (int r = 0; r < inner_corners_rows(); ++r) {
    for (int c = 0; c < inner_corners_cols(); ++c) corners.emplace_back(c * board_.square_m, r * board_.square_m, 0.0);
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
    for (int k = 0; k < per_side; ++k) points.push_back(from + (to - from) * (static_cast<double>(k) / per_side));
  }
  return points;
}

Eigen::Vector3d HeatedCheckerboardRenderer::centre_board() const {
  return {0.5 * (board_.squares_cols - 2) * board_.square_m, 0.5 * (board_.squares_rows - 2) * board_.square_m, 0.0};
}

int HeatedCheckerboardRenderer::material_code(double x, double y) const {
  const double s = board_.square_m, m = board_.margin_m;
  if (x < -s - m || y < -s - m || x > (board_.squares_cols - 1) * s + m || y > (board_.squares_rows - 1) * s + m) {
    return -1;
  }
  const int i = static_cast<int>(std::floor(x / s)) + 1;
  const int j = static_cast<int>(std::floor(y / s)) + 1;
  if (i < 0 || j < 0 || i >= board_.squares_cols || j >= board_.squares_rows) return 0;
  return 1 + j * board_.squares_cols + i;
}

double HeatedCheckerboardRenderer::observed_radiance(double x, double y) const {
  const double s = board_.square_m, m = board_.margin_m;
  if (x < -s - m || y < -s - m || x > (board_.squares_cols - 1) * s + m || y > (board_.squares_rows - 1) * s + m) {
    return background_radiance_;
  }
  const int i = static_cast<int>(std::floor(x / s)) + 1;
  const int j = static_cast<int>(std::floor(y / s)) + 1;
  if (i < 0 || j < 0 || i >= board_.squares_cols || j >= board_.squares_rows || (i + j) % 2 != 0) {
    return cold_radiance_;  // a cold square or the frame
  }
  const auto& table = imager_.truth_model().table();
  const double warm = board_.warm_temperature_c + board_.warm_gradient_k_per_m * x;
  return board_.board_emissivity * table.radiance_w_m2_sr(warm) +
         (1.0 - board_.board_emissivity) * table.radiance_w_m2_sr(board_.reflected_temperature_c);
}

CheckerboardFrame HeatedCheckerboardRenderer::render(const Eigen::Isometry3d& T_cam_board, double time_s) {
  const int w = camera_.width_px(), h = camera_.height_px();
  const Eigen::Matrix3d R = T_cam_board.linear();
  const Eigen::Vector3d t = T_cam_board.translation();
  const Eigen::Vector3d normal = R.col(2);
  const double plane_offset = normal.dot(t);  // n . p = n . t on the board plane
  const auto& table = imager_.truth_model().table();
  // Board coordinates of every pixel corner; NaN where the ray misses the plane (parallel or behind).
  std::vector<Eigen::Vector2d> on_board(corner_rays_.size());
  for (std::size_t k = 0; k < corner_rays_.size(); ++k) {
    const Eigen::Vector3d& ray = corner_rays_[k];
    const double denominator = normal.dot(ray);
    const double range = std::abs(denominator) > 1e-12 ? plane_offset / denominator : -1.0;
    if (range <= 0.0) {
      on_board[k] = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    on_board[k] = (R.transpose() * (range * ray - t)).head<2>();
  }
  const int n = board_.edge_supersampling;
  std::vector<double> mean_radiance(imager_.pixel_count());
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t k00 = static_cast<std::size_t>(v) * (w + 1) + u;
      const Eigen::Vector2d& c00 = on_board[k00];
      const Eigen::Vector2d& c10 = on_board[k00 + 1];
      const Eigen::Vector2d& c01 = on_board[k00 + w + 1];
      const Eigen::Vector2d& c11 = on_board[k00 + w + 2];
      double& out = mean_radiance[static_cast<std::size_t>(v) * w + u];
      if (!c00.allFinite() || !c10.allFinite() || !c01.allFinite() || !c11.allFinite()) {
        out = background_radiance_;  // at the board's horizon: the wall
        continue;
      }
      const int code = material_code(c00.x(), c00.y());
      if (code == material_code(c10.x(), c10.y()) && code == material_code(c01.x(), c01.y()) &&
          code == material_code(c11.x(), c11.y())) {
        const Eigen::Vector2d centre = 0.25 * (c00 + c10 + c01 + c11);  // the warm gradient is linear
        out = observed_radiance(centre.x(), centre.y());
        continue;
      }
      double sum = 0.0;
      for (int j = 0; j < n; ++j) {
        const double b = (j + 0.5) / n;
        const Eigen::Vector2d left = (1.0 - b) * c00 + b * c01, right = (1.0 - b) * c10 + b * c11;
        for (int i = 0; i < n; ++i) {
          const double a = (i + 0.5) / n;
          const Eigen::Vector2d p = (1.0 - a) * left + a * right;
          sum += observed_radiance(p.x(), p.y());
        }
      }
      out = sum / (n * n);
    }
  }
  gaussian_blur(mean_radiance, camera_.width_px(), camera_.height_px(), board_.optics_blur_sigma_px);
  std::vector<SceneSample> scene(mean_radiance.size());
  for (std::size_t p = 0; p < scene.size(); ++p) {
    const double apparent_c = table.temperature_c_from_radiance(mean_radiance[p]);
    scene[p] = SceneSample{apparent_c, 1.0, apparent_c};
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
