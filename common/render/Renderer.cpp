#include "common/render/Renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "common/render/Annotations.hpp"
#include "common/render/EyeDomeLighting.hpp"
#include "common/render/HoleFilling.hpp"
#include "common/render/SplatBuffer.hpp"
#include "common/render/ViewCamera.hpp"

namespace thermolio::render {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A uniform cloud still gets a colour bar that reads: one degree around its temperature.
constexpr double kMinRangeSpanC = 1.0;
const cv::Vec3b kBackground(255, 255, 255);
const cv::Vec3b kNoTemperature(170, 170, 170);  // a voxel without a finite temperature

std::string thousands(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string size_text(float metres) {
  char buf[32];
  if (metres >= 0.01f) {
    std::snprintf(buf, sizeof(buf), "%g cm", std::round(metres * 1000.0) / 10.0);
  } else {
    std::snprintf(buf, sizeof(buf), "%g mm", std::round(metres * 10000.0) / 10.0);
  }
  return buf;
}

std::string degrees_text(double deg) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%s%g\u00b0", deg < 0 ? "\u2212" : "", std::abs(deg));
  return buf;
}

std::string info_line(std::span<const fusion::VoxelRecord> voxels, const RenderConfig& config,
                      const mapio::TemperatureRange& range, bool robust) {
  // The distinct voxel sizes (normally one, or the map's and the fine stationary one).
  std::vector<float> sizes;
  const std::size_t stride = std::max<std::size_t>(1, voxels.size() / 100000);
  for (std::size_t i = 0; i < voxels.size() && sizes.size() < 3; i += stride) {
    const float s = voxels[i].voxel_size_m;
    if (s > 0 && std::none_of(sizes.begin(), sizes.end(), [s](float t) { return std::abs(t - s) < 1e-6f; })) {
      sizes.push_back(s);
    }
  }
  std::sort(sizes.rbegin(), sizes.rend());
  std::string text = thousands(voxels.size()) + " voxels";
  if (!sizes.empty()) {
    text += " of ";
    for (std::size_t i = 0; i < sizes.size(); ++i) text += (i ? " / " : "") + size_text(sizes[i]);
  }
  char buf[160];
  std::snprintf(buf, sizeof(buf), "   \u00b7   %s %s%.1f \u2013 %s%.1f \u00b0C%s",
                std::string(mapio::colormap_name(config.colormap)).c_str(), range.min_c < 0 ? "\u2212" : "",
                std::abs(range.min_c), range.max_c < 0 ? "\u2212" : "", std::abs(range.max_c),
                robust ? " (1st\u201399th percentile)" : "");
  text += buf;
  text += "   \u00b7   ";
  text += config.projection == RenderConfig::Projection::kPerspective ? "perspective" : "orthographic";
  if (!config.eye_m) {
    text +=
        ", azimuth " + degrees_text(config.azimuth_deg) + ", elevation " + degrees_text(config.elevation_deg);
  }
  return text;
}

struct Rendered {
  cv::Mat image;
  RenderSummary summary;
};

Rendered render_mat(std::span<const fusion::VoxelRecord> voxels, const RenderConfig& config) {
  config.validate();
  if (voxels.empty()) throw std::invalid_argument("nothing to render: no voxels");
  if (voxels.size() >= SplatBuffer::kEmpty) {
    throw std::invalid_argument("too many voxels to render: " + std::to_string(voxels.size()));
  }
  Rendered out;
  RenderSummary& sum = out.summary;
  sum.voxels = voxels.size();

  auto t0 = Clock::now();
  const Layout layout = make_layout(config);
  ViewCamera camera;
  try {
    camera = fit_view(voxels, config, layout.fit);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("nothing to render: ") + e.what());
  }
  sum.target_distance_m = camera.target_distance_m();
  sum.camera = camera;
  sum.range_robust = !config.range.has_value();
  const auto t_range = Clock::now();
  mapio::TemperatureRange range = config.range ? *config.range : mapio::robust_range(voxels);
  sum.range_ms = ms_since(t_range);
  if (!(range.max_c - range.min_c >= kMinRangeSpanC * 1e-3)) {
    const double mid = std::isfinite(range.min_c) ? 0.5 * (range.min_c + range.max_c) : 0.0;
    range = {mid - 0.5 * kMinRangeSpanC, mid + 0.5 * kMinRangeSpanC};
  }
  sum.range = range;
  sum.fit_ms = ms_since(t0);

  t0 = Clock::now();
  SplatBuffer buffer(layout.view.width_px, layout.view.height_px);
  sum.voxels_in_view = splat_voxels(voxels, camera, config, buffer).in_view;
  fill_holes(buffer, voxels, camera);
  sum.splat_ms = ms_since(t0);

  t0 = Clock::now();
  const std::vector<float> shade = eye_dome_shading(buffer, voxels, camera, config.eye_dome_strength);
  std::array<cv::Vec3f, 256> lut;
  for (int i = 0; i < 256; ++i) {
    const auto rgb = mapio::colour(config.colormap, i / 255.0);
    lut[static_cast<std::size_t>(i)] = cv::Vec3f(rgb[2], rgb[1], rgb[0]);
  }
  out.image = cv::Mat(config.height_px, config.width_px, CV_8UC3,
                      cv::Scalar(kBackground[0], kBackground[1], kBackground[2]));
  const float lo = static_cast<float>(range.min_c);
  const float to_lut = static_cast<float>(255.0 / (range.max_c - range.min_c));
  bool above = false, below = false;
  const int vw = layout.view.width_px;
  for (int y = 0; y < layout.view.height_px; ++y) {
    auto* row = out.image.ptr<cv::Vec3b>(layout.view.y_px + y) + layout.view.x_px;
    for (int x = 0; x < vw; ++x) {
      const std::size_t at =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(vw) + static_cast<std::size_t>(x);
      const uint32_t id = buffer.indices()[at];
      if (id == SplatBuffer::kEmpty) continue;
      ++sum.pixels_covered;
      const float t = voxels[id].temperature_c;
      cv::Vec3f c(kNoTemperature[0], kNoTemperature[1], kNoTemperature[2]);
      if (std::isfinite(t)) {
        const float f = (t - lo) * to_lut;
        above |= f > 255.5f;
        below |= f < -0.5f;
        c = lut[static_cast<std::size_t>(std::clamp(std::lround(f), 0L, 255L))];
      }
      const float s = shade[at];
      row[x] = cv::Vec3b(cv::saturate_cast<uint8_t>(c[0] * s), cv::saturate_cast<uint8_t>(c[1] * s),
                         cv::saturate_cast<uint8_t>(c[2] * s));
    }
  }
  sum.shade_ms = ms_since(t0);

  t0 = Clock::now();
  Legend legend;
  legend.title = config.title;
  if (config.show_info) legend.info = info_line(voxels, config, range, sum.range_robust);
  legend.colormap = config.colormap;
  legend.range = range;
  legend.above_range = above;
  legend.below_range = below;
  const AnnotationRects rects = draw_annotations(out.image, layout, legend, camera);
  sum.view_rect = {layout.view.x_px, layout.view.y_px, layout.view.width_px, layout.view.height_px};
  sum.fit_rect = {layout.view.x_px + layout.fit.x_px, layout.view.y_px + layout.fit.y_px, layout.fit.width_px,
                  layout.fit.height_px};
  sum.colour_bar_rect = rects.colour_bar;
  sum.scale_bar_rect = rects.scale_bar;
  sum.scale_bar_m = rects.scale_bar_m;
  sum.annotate_ms = ms_since(t0);
  return out;
}

}  // namespace

std::optional<Eigen::Vector2f> image_point(const RenderSummary& summary, const Eigen::Vector3f& p_world_m) {
  float u = 0, v = 0, depth = 0;
  if (!summary.camera.project(p_world_m, u, v, depth)) return std::nullopt;
  return Eigen::Vector2f(static_cast<float>(summary.view_rect[0]) + u, static_cast<float>(summary.view_rect[1]) + v);
}

RenderedImage render_image(std::span<const fusion::VoxelRecord> voxels, const RenderConfig& config,
                           RenderSummary* summary) {
  Rendered r = render_mat(voxels, config);
  RenderedImage img;
  img.width_px = r.image.cols;
  img.height_px = r.image.rows;
  img.bgr.assign(r.image.data, r.image.data + r.image.total() * r.image.elemSize());
  if (summary) *summary = r.summary;
  return img;
}

RenderSummary render_png(std::span<const fusion::VoxelRecord> voxels, const RenderConfig& config,
                         const std::string& png_path) {
  Rendered r;
  try {
    r = render_mat(voxels, config);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(png_path + ": " + e.what());
  }
  const auto t0 = Clock::now();
  bool ok = false;
  try {
    // Level 3: ~2x faster than the default with files only slightly larger (a rendering is mostly flat).
    ok = cv::imwrite(png_path, r.image, {cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw std::runtime_error(png_path + ": cannot write PNG: " + e.what());
  }
  if (!ok) throw std::runtime_error(png_path + ": cannot write PNG (folder missing or not writable?)");
  r.summary.encode_ms = ms_since(t0);
  return r.summary;
}

}  // namespace thermolio::render
