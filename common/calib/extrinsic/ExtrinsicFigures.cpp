#include "common/calib/extrinsic/ExtrinsicFigures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/camera/PinholeCamera.hpp"
#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/Colormap.hpp"
#include "common/render/Renderer.hpp"
#include "common/util/Folders.hpp"
#include "common/util/Percentile.hpp"

namespace thermolio::calib {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// 0 for no values: an image without a finite pixel, a cloud of which no point projects. Reorders `values`.
double nearest_rank_percentile(std::vector<float>& values, double pct) {
  return values.empty() ? 0.0 : util::percentile(values, pct, util::PercentileMethod::kNearest);
}

mapio::TemperatureRange robust_image_range(const cv::Mat1f& image) {
  std::vector<float> finite;
  finite.reserve(image.total());
  for (const float t : image) {
    if (std::isfinite(t)) finite.push_back(t);
  }
  return {nearest_rank_percentile(finite, 1), nearest_rank_percentile(finite, 99)};
}

cv::Vec3b bgr(const std::array<uint8_t, 3>& rgb) { return {rgb[2], rgb[1], rgb[0]}; }

cv::Mat3b upscaled(const cv::Mat3b& image, int factor) {
  if (factor == 1) return image;
  cv::Mat3b out;
  cv::resize(image, out, cv::Size(), factor, factor, cv::INTER_NEAREST);
  return out;
}

// Pixel centre (u, v) of the original image in the upscaled one.
cv::Point scaled_point(const Eigen::Vector2d& pixel, int factor) {
  return {static_cast<int>(std::lround((pixel.x() + 0.5) * factor - 0.5)),
          static_cast<int>(std::lround((pixel.y() + 0.5) * factor - 0.5))};
}

// Paints the (upscaled) pixel an edge pixel falls in, so one-pixel edges stay visible in the enlarged figure.
void paint_pixel(cv::Mat3b& image, const Eigen::Vector2d& pixel, int factor, const cv::Vec3b& colour) {
  const int u = static_cast<int>(std::lround(pixel.x())), v = static_cast<int>(std::lround(pixel.y()));
  for (int dv = 0; dv < factor; ++dv) {
    for (int du = 0; du < factor; ++du) {
      const int x = u * factor + du, y = v * factor + dv;
      if (x >= 0 && y >= 0 && x < image.cols && y < image.rows) image(y, x) = colour;
    }
  }
}

void label(cv::Mat3b& image, const std::string& text) {
  cv::putText(image, text, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

void require_image(const cv::Mat1f* image) {
  if (!image || image->empty()) throw std::invalid_argument("extrinsic figures: temperature_c image is missing or empty");
}

void require_camera_size(const cv::Mat1f& image, const camera::CameraIntrinsics& intrinsics) {
  if (image.cols != intrinsics.width_px || image.rows != intrinsics.height_px) {
    throw std::invalid_argument("extrinsic figures: temperature_c is " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + ", the camera " + std::to_string(intrinsics.width_px) +
                                "x" + std::to_string(intrinsics.height_px));
  }
}

void write_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error(path + ": cannot write PNG");
}

}  // namespace

void ExtrinsicFigureConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  if (max_depth_m > 0 && max_depth_m <= min_depth_m) {
    config::refuse(where, "max_depth_m", max_depth_m, "must exceed min_depth_m (or be 0)");
  }
}

std::vector<float> sample_point_temperatures(std::span<const Eigen::Vector3f> cloud_lidar_m,
                                             const cv::Mat1f& temperature_c,
                                             const camera::CameraIntrinsics& intrinsics,
                                             const Eigen::Isometry3d& T_cam_lidar) {
  require_image(&temperature_c);
  require_camera_size(temperature_c, intrinsics);
  const camera::PinholeCamera camera(intrinsics);
  std::vector<float> out(cloud_lidar_m.size(), kNaN);
  const int w = temperature_c.cols, h = temperature_c.rows;
  for (std::size_t i = 0; i < cloud_lidar_m.size(); ++i) {
    const auto pixel = camera.project(T_cam_lidar * cloud_lidar_m[i].cast<double>());
    if (!pixel) continue;
    const double u = std::clamp(pixel->x(), 0.0, w - 1.0), v = std::clamp(pixel->y(), 0.0, h - 1.0);
    const int u0 = std::min(static_cast<int>(u), std::max(0, w - 2));
    const int v0 = std::min(static_cast<int>(v), std::max(0, h - 2));
    const int u1 = std::min(u0 + 1, w - 1), v1 = std::min(v0 + 1, h - 1);
    const double a = u - u0, b = v - v0;
    out[i] = static_cast<float>((1 - a) * (1 - b) * temperature_c(v0, u0) + a * (1 - b) * temperature_c(v0, u1) +
                                (1 - a) * b * temperature_c(v1, u0) + a * b * temperature_c(v1, u1));
  }
  return out;
}

cv::Mat3b render_thermal_edges(const cv::Mat1f& temperature_c, const ThermalEdges* edges,
                               const ExtrinsicFigureConfig& config) {
  config.validate();
  require_image(&temperature_c);
  const auto range = robust_image_range(temperature_c);
  cv::Mat3b image(temperature_c.size());
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const float t = temperature_c(v, u);
      image(v, u) = std::isfinite(t) ? bgr(mapio::colour(mapio::Colormap::kIron, mapio::range_fraction(range, t)))
                                     : cv::Vec3b(128, 128, 128);
    }
  }
  cv::Mat3b out = upscaled(image, config.upscale);
  if (edges) {
    for (const auto& p : edges->pixels) paint_pixel(out, p, config.upscale, cv::Vec3b(255, 255, 0));
  }
  label(out, "thermal edges (cyan, " + std::to_string(edges ? edges->pixels.size() : 0) + " px), iron " +
                 std::to_string(static_cast<int>(std::lround(range.min_c))) + ".." +
                 std::to_string(static_cast<int>(std::lround(range.max_c))) + " C");
  return out;
}

cv::Mat3b render_depth_overlay(const ExtrinsicFigureInput& input, const ExtrinsicFigureConfig& config) {
  config.validate();
  require_image(input.temperature_c);
  require_camera_size(*input.temperature_c, input.intrinsics);
  const cv::Mat1f& temperature = *input.temperature_c;
  const camera::PinholeCamera camera(input.intrinsics);
  const int s = config.upscale;
  // Grey thermal background, dimmed so the depth colours read.
  const auto range = robust_image_range(temperature);
  cv::Mat3b grey(temperature.size());
  for (int v = 0; v < grey.rows; ++v) {
    for (int u = 0; u < grey.cols; ++u) {
      const float t = temperature(v, u);
      const auto g = static_cast<uint8_t>(std::isfinite(t) ? 40 + 150 * mapio::range_fraction(range, t) : 0);
      grey(v, u) = cv::Vec3b(g, g, g);
    }
  }
  cv::Mat3b out = upscaled(grey, s);
  // Nearest point per (upscaled) pixel.
  cv::Mat1f depth(out.size(), std::numeric_limits<float>::infinity());
  std::vector<float> depths;
  const int r = config.point_radius_px;
  for (const auto& point : input.cloud_lidar_m) {
    const Eigen::Vector3d pc = input.T_cam_lidar * point.cast<double>();
    const auto pixel = camera.project(pc);
    if (!pixel) continue;
    const auto z = static_cast<float>(pc.norm());
    depths.push_back(z);
    const cv::Point c = scaled_point(*pixel, s);
    for (int dv = -r; dv <= r; ++dv) {
      for (int du = -r; du <= r; ++du) {
        const int u = c.x + du, v = c.y + dv;
        if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows) continue;
        depth(v, u) = std::min(depth(v, u), z);
      }
    }
  }
  double min_depth = config.min_depth_m, max_depth = config.max_depth_m;
  if (max_depth <= 0) {
    min_depth = nearest_rank_percentile(depths, 2);
    max_depth = std::max(nearest_rank_percentile(depths, 98), min_depth + 0.1);
  }
  const mapio::TemperatureRange depth_range{min_depth, max_depth};
  for (int v = 0; v < out.rows; ++v) {
    for (int u = 0; u < out.cols; ++u) {
      if (std::isfinite(depth(v, u))) {
        out(v, u) = bgr(mapio::colour(mapio::Colormap::kRainbow, mapio::range_fraction(depth_range, depth(v, u))));
      }
    }
  }
  if (input.thermal_edges) {
    for (const auto& p : input.thermal_edges->pixels) paint_pixel(out, p, s, cv::Vec3b(255, 255, 255));
  }
  if (input.lidar_edges) {
    for (const auto& point : input.lidar_edges->points) {
      const auto pixel = camera.project(input.T_cam_lidar * point.point_m);
      if (pixel) cv::circle(out, scaled_point(*pixel, s), s, cv::Scalar(255, 0, 255), -1);
    }
  }
  label(out, "LiDAR depth " + std::to_string(static_cast<int>(std::lround(min_depth))) + ".." +
                 std::to_string(static_cast<int>(std::lround(max_depth))) +
                 " m on the thermal image; white: thermal edges, magenta: LiDAR edges");
  return out;
}

ExtrinsicFigurePaths write_extrinsic_figures(const ExtrinsicFigureInput& input, const std::string& out_dir,
                                             const std::string& prefix, const ExtrinsicFigureConfig& config) {
  config.validate();
  require_image(input.temperature_c);
  const std::filesystem::path dir = util::create_folder(out_dir);
  ExtrinsicFigurePaths paths;
  paths.thermal_edges_png = (dir / (prefix + "_thermal_edges.png")).string();
  write_png(paths.thermal_edges_png, render_thermal_edges(*input.temperature_c, input.thermal_edges, config));
  paths.depth_overlay_png = (dir / (prefix + "_lidar_depth.png")).string();
  write_png(paths.depth_overlay_png, render_depth_overlay(input, config));

  const std::vector<float> temperatures =
      sample_point_temperatures(input.cloud_lidar_m, *input.temperature_c, input.intrinsics, input.T_cam_lidar);
  std::vector<fusion::VoxelRecord> voxels;
  for (std::size_t i = 0; i < temperatures.size(); ++i) {
    if (!std::isfinite(temperatures[i])) continue;
    fusion::VoxelRecord record;
    record.position_m = input.cloud_lidar_m[i];
    record.temperature_c = record.temperature_min_c = record.temperature_max_c = temperatures[i];
    record.weight_sum = 1;
    record.observations = 1;
    record.voxel_size_m = static_cast<float>(config.cloud_voxel_size_m);
    voxels.push_back(record);
  }
  paths.points_coloured = voxels.size();
  if (!voxels.empty()) {
    render::RenderConfig view;
    view.width_px = config.cloud_width_px;
    view.height_px = config.cloud_height_px;
    view.azimuth_deg = config.cloud_azimuth_deg;
    view.elevation_deg = config.cloud_elevation_deg;
    view.title = "LiDAR cloud coloured by the temperature it samples through T_cam_lidar";
    paths.colourised_cloud_png = (dir / (prefix + "_colourised_cloud.png")).string();
    render::render_png(voxels, view, paths.colourised_cloud_png);
  }
  return paths;
}

}  // namespace thermolio::calib
