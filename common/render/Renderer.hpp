#pragma once
// CPU rendering of the thermal voxel map into a PNG: fitted (or given) perspective / orthographic camera,
// z-buffered splats coloured by temperature, eye-dome shading, title, °C colour bar, scale bar and axes.
// No OpenCV in this header; the image comes back as plain BGR bytes for tests and benchmarks.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/Colormap.hpp"
#include "common/render/RenderConfig.hpp"
#include "common/render/ViewCamera.hpp"

namespace thermolio::render {

struct RenderSummary {
  std::size_t voxels = 0;          // given
  std::size_t voxels_in_view = 0;  // splatted (in front of the camera, overlapping the view)
  std::size_t pixels_covered = 0;  // view pixels showing a voxel
  mapio::TemperatureRange range;   // what the colour bar spans
  bool range_robust = false;       // range from robust_range (not given)
  double scale_bar_m = 0;          // length of the scale bar
  double target_distance_m = 0;    // eye to target (the scale bar holds at this depth in perspective)
  // Where the parts of the image are, in image pixels [x, y, width, height]: the 3D view; the part of it
  // the camera is fitted to (its centre is the principal point, its height spans the vertical field of
  // view); the colour bar's gradient (max at the top); the scale bar.
  std::array<int, 4> view_rect{}, fit_rect{}, colour_bar_rect{}, scale_bar_rect{};
  // The camera the view was drawn with (it projects into view pixels; image_point() adds view_rect's corner),
  // so that marks can be put on the image afterwards.
  ViewCamera camera;
  // Milliseconds per stage (fit: camera and colour range, of which range_ms the robust range; splat incl.
  // hole filling; shade + colour; annotate; encode): for benchmarks.
  double fit_ms = 0, range_ms = 0, splat_ms = 0, shade_ms = 0, annotate_ms = 0, encode_ms = 0;
};

// Where a world point lands in the rendered image, image pixels (pixel i covers [i, i+1)); nullopt when it is
// nearer than the camera's near plane or behind it. The point may lie outside the view (or the image).
std::optional<Eigen::Vector2f> image_point(const RenderSummary& summary, const Eigen::Vector3f& p_world_m);

struct RenderedImage {
  int width_px = 0, height_px = 0;
  std::vector<uint8_t> bgr;  // row-major, 3 bytes per pixel (blue, green, red)
};

// Renders the voxels. Throws std::invalid_argument when there is nothing to render (no voxel, or none with
// a finite position) or the config is invalid (RenderConfig::validate).
RenderedImage render_image(std::span<const fusion::VoxelRecord> voxels, const RenderConfig& config,
                           RenderSummary* summary = nullptr);

// render_image + PNG file. Errors name the path: "view.png: nothing to render: no voxels",
// "out/view.png: cannot write PNG".
RenderSummary render_png(std::span<const fusion::VoxelRecord> voxels, const RenderConfig& config,
                         const std::string& png_path);

}  // namespace thermolio::render
