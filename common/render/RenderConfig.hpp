#pragma once
// What a rendering of the thermal voxel map looks like: image size, camera, splats, shading, colours and
// the annotations (title, °C colour bar, scale bar). Defaults give a 3/4 view from the south-east-ish
// corner above the model, the whole cloud in view, the iron palette over the robust 1-99 % range.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "common/config/Key.hpp"
#include "common/mapio/Colormap.hpp"

namespace thermolio::render {

struct RenderConfig {
  int width_px = config::key(&width_px, "width_px", 1600, {64, 16384}, "Image width, pixels");
  int height_px = config::key(&height_px, "height_px", 1000, {64, 16384}, "Image height, pixels");

  enum class Projection { kPerspective, kOrthographic };
  Projection projection =
      config::key(&projection, "projection", Projection::kPerspective,
                  {{Projection::kPerspective, "perspective"}, {Projection::kOrthographic, "orthographic"}},
                  "Projection of the view: perspective or orthographic");

  // View. Automatic unless given: the target is the centre of the cloud's (robust) extent and the eye is
  // placed along the azimuth/elevation direction as far as needed for the cloud to fill the view. With only
  // target_m given the direction and distance stay automatic; with eye_m given, the view direction is
  // eye -> target (the cloud's centre if target_m is not given). (No keys: a key cannot hold an optional
  // vector; validate() checks them.)
  std::optional<Eigen::Vector3d> eye_m, target_m;
  // World direction shown upwards; its items finite (the key's check), not zero (validate()).
  Eigen::Vector3d up =
      config::key(&up, "up", Eigen::Vector3d::UnitZ(), "World direction shown upwards, [x, y, z]");
  // Direction from the target towards the eye: azimuth counter-clockwise from +x about `up`, elevation
  // above the horizontal. -60 / 30: looking north-west-ish and down at 30 degrees.
  double azimuth_deg =
      config::key(&azimuth_deg, "azimuth_deg", -60.0,
                  "Direction from the target towards the eye, counter-clockwise from +x about "
                  "up, degrees");
  double elevation_deg =
      config::key(&elevation_deg, "elevation_deg", 30.0, {-90.0, 90.0},
                  "Eye above the horizontal seen from the target, degrees (90: plan view)");
  double vertical_fov_deg = config::key(&vertical_fov_deg, "vertical_fov_deg", 50.0, {1.0, 150.0},
                                        "Vertical field of view of the perspective projection, degrees");
  // Splat diameter in pixels; 0: each voxel's voxel_size_m projected at its depth, times splat_scale
  // (voxels hold the mean position of their points, not the voxel centre, so their discs must overlap to
  // close a surface: 2 covers mean positions up to a quarter voxel off centre), clamped to
  // [1, max_splat_px]. Pinholes left over are filled afterwards (HoleFilling.hpp).
  double point_size_px =
      config::key(&point_size_px, "point_size_px", 0.0, {0.0, 256.0},
                  "Splat diameter, pixels; 0: each voxel's size projected, times splat_scale");
  double splat_scale = config::key(&splat_scale, "splat_scale", 2.0, {config::positive, 10.0},
                                   "Factor on a voxel's projected size for its automatic splat diameter");
  double max_splat_px = config::key(&max_splat_px, "max_splat_px", 64.0, {1.0, 256.0},
                                    "Largest automatic splat diameter, pixels");

  // Eye-dome lighting: darkens a pixel by how much nearer its neighbours are (in pixel footprints), which
  // outlines silhouettes and shades slopes without normals. 0 turns it off.
  double eye_dome_strength =
      config::key(&eye_dome_strength, "eye_dome_strength", 1.0, {0.0, 10.0},
                  "Eye-dome lighting: how strongly nearer neighbours darken a pixel (0: off)");

  mapio::Colormap colormap = config::key(&colormap, "colormap", mapio::Colormap::kIron,
                                         {{mapio::Colormap::kIron, "iron"},
                                          {mapio::Colormap::kRainbow, "rainbow"},
                                          {mapio::Colormap::kGrey, "grey"}},
                                         "Palette of the temperatures");
  std::optional<mapio::TemperatureRange> range;  // default: mapio::robust_range (1 .. 99 %)

  // First line at the top; empty: no title line.
  std::string title = config::key(&title, "title", "", "Title line at the top of the image; empty: none");
  bool show_info =
      config::key(&show_info, "show_info", true, "A second line: voxel count, voxel size, range, view");

  // The keys' own checks and the rules across keys and of the fields without a key; throws
  // std::invalid_argument naming `where`.<field> ("RenderConfig.width_px: value 0 is out of range; ...").
  void validate(const std::string& where = "RenderConfig") const;
};

}  // namespace thermolio::render
