#include "clients/analyze/RenderCommand.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "clients/analyze/MapCommandOptions.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/config/KeyHelp.hpp"
#include "common/render/Renderer.hpp"

namespace thermolio::analyze {

namespace {

struct RenderOptions {
  MapSource source;
  ColourOptions colour;
  std::string out_path;
  bool ortho = false;
  std::vector<double> eye_m, target_m;
  std::vector<std::string> sets;  // --set KEY=VALUE over config, after the other options
  render::RenderConfig config;
};

int run_render(RenderOptions o) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadedMap map;
  try {
    map = load_map_for_command(o.source, "render");
  } catch (const MapInputError& e) {
    std::fprintf(stderr, "thermolio-analyze render: %s\n", e.what());
    return kExitBadInput;
  }
  std::printf("read %s\n", describe_map(map).c_str());
  std::fflush(stdout);
  render::RenderConfig& c = o.config;
  c.projection = o.ortho ? render::RenderConfig::Projection::kOrthographic
                         : render::RenderConfig::Projection::kPerspective;
  c.colormap = mapio::parse_colormap(o.colour.colormap);
  if (!o.colour.range.empty()) c.range = parse_range(o.colour.range);
  if (o.eye_m.size() == 3) c.eye_m = Eigen::Vector3d(o.eye_m[0], o.eye_m[1], o.eye_m[2]);
  if (o.target_m.size() == 3) c.target_m = Eigen::Vector3d(o.target_m[0], o.target_m[1], o.target_m[2]);
  if (c.title.empty())
    c.title = "Thermal model \u2013 " + std::filesystem::path(map.path).filename().string();
  try {
    config::ConfigSchema schema;
    schema.add_group("", &c);
    for (const std::string& assignment : o.sets) schema.set_assignment(assignment);
    c.validate();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "thermolio-analyze render: %s\n", e.what());
    return kExitBadInput;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "thermolio-analyze render: %s\n", e.what());
    return kExitBadInput;
  }
  render::RenderSummary s;
  try {
    s = render::render_png(map.voxels, c, o.out_path);
  } catch (const std::invalid_argument& e) {
    // Nothing to render (no finite position): the input's fault.
    std::fprintf(stderr, "thermolio-analyze render: %s (input %s)\n", e.what(), map.path.c_str());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-analyze render: %s\n", e.what());
    return kExitOutputError;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "wrote %s (%dx%d, %s, %zu of %zu voxels in view, %s %.2f .. %.2f degC%s, scale bar %g m) in %.1f s\n",
      o.out_path.c_str(), c.width_px, c.height_px,
      c.projection == render::RenderConfig::Projection::kOrthographic ? "orthographic" : "perspective",
      s.voxels_in_view, s.voxels, std::string(mapio::colormap_name(c.colormap)).c_str(), s.range.min_c,
      s.range.max_c, s.range_robust ? " (1st-99th percentile)" : "", s.scale_bar_m, seconds);
  return kExitOk;
}

}  // namespace

Subcommand add_render_command(CLI::App& parent) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* app = parent.add_subcommand(
      "render",
      "Render the thermal map to a PNG: voxels as z-buffered splats in a thermal colormap, eye-dome "
      "shading,\n"
      "a degC colour bar, a scale bar (perspective: true at the view centre's distance) and the axes. The\n"
      "view is fitted to the model from --azimuth-deg/--elevation-deg unless --eye/--target are given.\n"
      "Examples:\n"
      "  thermolio-analyze render --map out/map.tlmap --out out/view.png\n"
      "  thermolio-analyze render --recording run.mcap --out front.png --ortho --azimuth-deg -90 "
      "--elevation-deg 0\n"
      "  thermolio-analyze render --cloud model.ply --out top.png --ortho --elevation-deg 90 --range 10:30");
  add_map_source_options(app, o->source);
  app->add_option("-o,--out", o->out_path, "Output PNG")->required();
  add_colour_options(app, o->colour, false);
  app->add_flag("--ortho", o->ortho, "Orthographic projection (a true-scale elevation or plan view)");
  app->add_option("--azimuth-deg", o->config.azimuth_deg,
                  "View direction: from the model towards the eye, counter-clockwise from +x (-90: from -y)")
      ->check(CLI::Range(-360.0, 360.0))
      ->capture_default_str();
  app->add_option("--elevation-deg", o->config.elevation_deg, "Eye above the horizontal (90: plan view)")
      ->check(CLI::Range(-90.0, 90.0))
      ->capture_default_str();
  app->add_option("--eye", o->eye_m, "Eye position X Y Z in metres (world frame) instead of the fitted one")
      ->expected(3);
  app->add_option("--target", o->target_m, "Point X Y Z (m) at the centre of the view")->expected(3);
  app->add_option("--fov-deg", o->config.vertical_fov_deg, "Vertical field of view (perspective)")
      ->check(CLI::Range(1.0, 150.0))
      ->capture_default_str();
  app->add_option("--width-px", o->config.width_px, "Image width")
      ->check(CLI::Range(64, 16384))
      ->capture_default_str();
  app->add_option("--height-px", o->config.height_px, "Image height")
      ->check(CLI::Range(64, 16384))
      ->capture_default_str();
  app->add_option("--point-size-px", o->config.point_size_px,
                  "Splat diameter (0: each voxel's size projected)")
      ->check(CLI::Range(0.0, 256.0))
      ->capture_default_str();
  app->add_option("--title", o->config.title, "Title line (default: 'Thermal model - FILE')");
  // The keys from their declarations (common/render/RenderConfig.hpp).
  app->add_option("--set", o->sets,
                  "KEY=VALUE, repeatable: a key of the rendering, over the options above. Keys:" +
                      config::key_help_lines(config::keys_of<render::RenderConfig>()));
  return {app, [o] { return run_render(*o); }};
}

}  // namespace thermolio::analyze
