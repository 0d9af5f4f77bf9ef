#include "sim/calib/checkerboard/CheckerboardPoses.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim/thermal/FastGaussian.hpp"

namespace thermolio::sim {

void validate(const CheckerboardPoseConfig& c, const std::string& where) {
  config::validate_keys(c, where);
  if (c.max_distance_m < c.min_distance_m)
    config::refuse(where, "max_distance_m", c.max_distance_m, "must be at least min_distance_m");
  if (c.max_tilt_deg < c.min_tilt_deg)
    config::refuse(where, "max_tilt_deg", c.max_tilt_deg, "must be at least min_tilt_deg");
  if (c.max_draws_per_view < c.candidates_per_view)
    config::refuse(where, "max_draws_per_view", c.max_draws_per_view, "must be at least candidates_per_view");
}

namespace {

class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : bits_(seed) {}
  double operator()(double low, double high) {
    return low + (high - low) * (static_cast<double>(bits_.next_bits() >> 11) * 0x1.0p-53);
  }

 private:
  FastGaussian bits_;
};

// Smallest distance between neighbouring corners of a row-by-row grid with `cols` corners per row.
double min_spacing_px(const std::vector<Eigen::Vector2d>& pixels, int cols) {
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    if ((i + 1) % static_cast<std::size_t>(cols) != 0)
      spacing = std::min(spacing, (pixels[i + 1] - pixels[i]).norm());
    if (i + cols < pixels.size()) spacing = std::min(spacing, (pixels[i + cols] - pixels[i]).norm());
  }
  return spacing;
}

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Anchors in image fractions: centre first, then corners, then edge midpoints.
constexpr std::array<std::array<double, 2>, 9> kAnchors{{{0.5, 0.5},
                                                         {0.0, 0.0},
                                                         {1.0, 0.0},
                                                         {1.0, 1.0},
                                                         {0.0, 1.0},
                                                         {0.5, 0.0},
                                                         {1.0, 0.5},
                                                         {0.5, 1.0},
                                                         {0.0, 0.5}}};

}  // namespace

std::vector<Eigen::Isometry3d> random_checkerboard_poses(const HeatedCheckerboardRenderer& renderer,
                                                         int views, std::uint64_t seed,
                                                         const CheckerboardPoseConfig& config) {
  validate(config);
  if (views < 0) throw std::invalid_argument("random_checkerboard_poses: views must be >= 0");
  const camera::PinholeCamera& camera = renderer.camera();
  const std::vector<Eigen::Vector3d> outline = renderer.outline_board(12);
  const std::vector<Eigen::Vector3d> corners = renderer.inner_corners_board();
  const Eigen::Vector3d centre = renderer.centre_board();
  const int cols = renderer.inner_corners_cols();
  const double w = camera.width_px(), h = camera.height_px(), margin = config.edge_margin_px;
  Uniform uniform(seed);

  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < views; ++k) {
    const auto& anchor_fraction = kAnchors[static_cast<std::size_t>(k) % kAnchors.size()];
    const Eigen::Vector2d anchor(anchor_fraction[0] * (w - 1), anchor_fraction[1] * (h - 1));
    const bool centre_anchor = k % static_cast<int>(kAnchors.size()) == 0;
    double best_score = std::numeric_limits<double>::infinity();
    Eigen::Isometry3d best = Eigen::Isometry3d::Identity();
    int valid = 0;
    for (int draw = 0; draw < config.max_draws_per_view && valid < config.candidates_per_view; ++draw) {
      // Line of sight to the board centre: through a random pixel (drawn over the whole image; the score
      // pulls the board toward the anchor).
      const auto sight = camera.unproject({uniform(0.0, w - 1), uniform(0.0, h - 1)});
      if (!sight) continue;
      const Eigen::Vector3d d = sight->normalized();
      // Facing orientation: board z along the line of sight (into the board), board x near the camera's x.
      Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX() - d * d.x();
      x_axis.normalize();
      Eigen::Matrix3d facing;
      facing.col(0) = x_axis;
      facing.col(1) = d.cross(x_axis);
      facing.col(2) = d;
      // Tilt about a random axis perpendicular to the line of sight, then roll about the board's normal.
      const double axis_angle = uniform(0.0, 2.0 * std::numbers::pi);
      const Eigen::Vector3d tilt_axis =
          std::cos(axis_angle) * facing.col(0) + std::sin(axis_angle) * facing.col(1);
      const double tilt = uniform(config.min_tilt_deg, config.max_tilt_deg) * kDegToRad;
      const double roll = uniform(-config.max_roll_deg, config.max_roll_deg) * kDegToRad;
      const Eigen::Matrix3d R = Eigen::AngleAxisd(tilt, tilt_axis).toRotationMatrix() * facing *
                                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const double distance = uniform(config.min_distance_m, config.max_distance_m);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = R;
      T.translation() = distance * d - R * centre;

      bool inside = true;
      for (const Eigen::Vector3d& p : outline) {
        const auto pixel = camera.project(T * p);
        if (!pixel || pixel->x() < margin || pixel->y() < margin || pixel->x() > w - 1 - margin ||
            pixel->y() > h - 1 - margin) {
          inside = false;
          break;
        }
      }
      if (!inside) continue;
      std::vector<Eigen::Vector2d> pixels;
      for (const Eigen::Vector3d& c : corners) {
        const auto pixel = camera.project(T * c);
        if (!pixel) break;
        pixels.push_back(*pixel);
      }
      if (pixels.size() != corners.size() || min_spacing_px(pixels, cols) < config.min_corner_spacing_px)
        continue;
      ++valid;
      double score = 0.0;
      if (centre_anchor) {
        score = uniform(0.0, 1.0);  // any valid pose near the centre of the draw distribution
      } else {
        score = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& pixel : pixels) score = std::min(score, (pixel - anchor).norm());
      }
      if (score < best_score) {
        best_score = score;
        best = T;
      }
    }
    if (valid == 0) {
      throw std::runtime_error(
          "random_checkerboard_poses: no pose of the board fits inside the image for view " +
          std::to_string(k) + " (board too large for the distance range?)");
    }
    poses.push_back(best);
  }
  return poses;
}

}  // namespace thermolio::sim
