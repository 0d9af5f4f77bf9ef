#include "clients/analyze/ExportCommand.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "clients/analyze/MapCommandOptions.hpp"
#include "common/mapio/CloudWriter.hpp"

namespace thermolio::analyze {

namespace {

struct ExportOptions {
  MapSource source;
  ColourOptions colour;
  std::string out_path;
  bool json = false;
};

int run_export(const ExportOptions& o, const CLI::App& app) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!mapio::is_cloud_extension_supported(o.out_path)) {
    std::fprintf(stderr, "thermolio-analyze export: %s: unknown format; use .ply, .pcd, .las or .csv\n",
                 o.out_path.c_str());
    return kExitBadInput;
  }
  LoadedMap map;
  try {
    map = load_map_for_command(o.source, "export");
  } catch (const MapInputError& e) {
    std::fprintf(stderr, "thermolio-analyze export: %s\n", e.what());
    return kExitBadInput;
  }
  const std::string summary = describe_map(map);
  if (!o.json) std::printf("read %s\n", summary.c_str());
  mapio::ExportOptions options;
  const bool with_rgb = app.get_option("--colormap")->count() > 0 || app.get_option("--range")->count() > 0;
  if (with_rgb) options.colormap = mapio::parse_colormap(o.colour.colormap);
  if (!o.colour.range.empty()) options.range = parse_range(o.colour.range);
  const mapio::TemperatureRange range = options.range ? *options.range : mapio::robust_range(map.voxels);
  try {
    mapio::write_cloud(o.out_path, map.voxels, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-analyze export: %s\n", e.what());
    return kExitOutputError;
  }
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(o.out_path, ec);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.json) {
    nlohmann::json j;
    j["input"] = map.path;
    j["input_kind"] = map.kind;
    j["voxels"] = map.voxels.size();
    j["tiles"] = map.tiles;
    if (!map.device_id.empty()) j["device_id"] = map.device_id, j["session_id"] = map.session_id;
    j["output"] = o.out_path;
    j["output_bytes"] = ec ? 0 : bytes;
    j["colormap"] = with_rgb ? std::string(mapio::colormap_name(*options.colormap)) : std::string();
    j["range_min_c"] = range.min_c;
    j["range_max_c"] = range.max_c;
    j["range_robust"] = !options.range.has_value();
    j["seconds"] = seconds;
    j["notes"] = map.notes;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    char rgb[96] = "";
    if (with_rgb) {
      std::snprintf(rgb, sizeof(rgb), ", RGB %s over %.2f .. %.2f degC%s",
                    std::string(mapio::colormap_name(*options.colormap)).c_str(), range.min_c, range.max_c,
                    options.range ? "" : " (1st-99th percentile)");
    }
    std::printf("wrote %s (%.1f MB%s) in %.1f s\n", o.out_path.c_str(), ec ? 0.0 : double(bytes) / 1e6, rgb,
                seconds);
  }
  return kExitOk;
}

}  // namespace

Subcommand add_export_command(CLI::App& parent) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* app = parent.add_subcommand(
      "export",
      "Write the thermal map as a point cloud: one point per voxel with its temperature (degC) and "
      "statistics.\n"
      "Format by extension: .ply (binary, CloudCompare reads the scalar fields), .pcd (PCL), .las (LAS 1.4,\n"
      "temperature in extra bytes), .csv. With --colormap or --range the points also get RGB.\n"
      "Examples:\n"
      "  thermolio-analyze export --map out/map.tlmap --out out/model.ply\n"
      "  thermolio-analyze export --recording run.mcap --out model.las --colormap iron --range 5:35\n"
      "  thermolio-analyze export --cloud model.ply --out model.csv --json");
  add_map_source_options(app, o->source);
  app->add_option("-o,--out", o->out_path, "Output file: .ply, .pcd, .las or .csv")->required();
  add_colour_options(app, o->colour, true);
  app->add_flag("--json", o->json,
                "Print the summary as JSON (keys: voxels, tiles, output, range_min_c, ...)");
  return {app, [o, app] { return run_export(*o, *app); }};
}

}  // namespace thermolio::analyze
