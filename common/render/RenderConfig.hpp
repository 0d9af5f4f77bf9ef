#pragma once
// What a rendering of the thermal voxel map looks like: image size, camera, splats, shading, colours and
// the annotations (title, °C colour bar, scale bar). Defaults give a 3/4 view from the south-east-ish
// corner above the model, the whole cloud in view, the iron palette over the robust 1-99 % range.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "common/mapio/Colormap.hpp"

namespace thermolio::render {

struct RenderConfig {
  int width_px = 1600, height_px = 1000;

  enum class Projection { kPerspective, kOrthographic };
  Projection projection = Projection::kPerspective;

  // View. Automatic unless given: the target is the centre of the cloud's (robust) extent and the eye is
  // placed along the azimuth/elevation direction as far as needed for the cloud to fill the view. With only
  // target_m given the direction and distance stay automatic; with eye_m given, the view direction is
  // eye -> target (the cloud's centre if target_m is not given).
  std::optional<Eigen::Vector3d> eye_m, target_m;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // world direction shown upwards
  // Direction from the target towards the eye: azimuth counter-clockwise from +x about `up`, elevation
  // above the horizontal. -60 / 30: looking north-west-ish and down at 30 degrees.
  double azimuth_deg = -60, elevation_deg = 30;
  double vertical_fov_deg = 50;  // perspective only
  // Splat diameter in pixels; 0: each voxel's voxel_size_m projected at its depth, times splat_scale
  // (voxels hold the mean position of their points, not the voxel centre, so their discs must overlap to
  // close a surface: 2 covers mean positions up to a quarter voxel off centre), clamped to
  // [1, max_splat_px]. Pinholes left over are filled afterwards (HoleFilling.hpp).
  double point_size_px = 0;
  double splat_scale = 2.0;
  double max_splat_px = 64;

  // Eye-dome lighting: darkens a pixel by how much nearer its neighbours are (in pixel footprints), which
  // outlines silhouettes and shades slopes without normals. 0 turns it off.
  double eye_dome_strength = 1.0;

  mapio::Colormap colormap = mapio::Colormap::kIron;
  std::optional<mapio::TemperatureRange> range;  // default: mapio::robust_range (1 .. 99 %)

  std::string title;      // first line at the top; empty: no title line
  bool show_info = true;  // a second line: voxel count, voxel size, range, view

  // Throws std::invalid_argument naming the field ("RenderConfig.width_px must be in 64 .. 16384, got 0").
  void validate() const;
};

}  // namespace thermolio::render
