#include "clients/analyze/MapCommandOptions.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace thermolio::analyze {

void add_map_source_options(CLI::App* app, MapSource& source) {
  auto* map =
      app->add_option("--map", source.map_path, "A saved thermal map (map.tlmap, from `save` or --map-out)");
  auto* rec = app->add_option("--recording", source.recording_path,
                              "A recording (MCAP): the newest revision of each thermolio/map_tile tile");
  auto* cloud =
      app->add_option("--cloud", source.cloud_path,
                      "A PLY cloud with x y z temperature (ours, or CloudCompare's scalar_ fields)");
  map->excludes(rec)->excludes(cloud);
  rec->excludes(map)->excludes(cloud);
  cloud->excludes(map)->excludes(rec);
  app->add_option("--device", source.device_id, "Recording with several rigs: use this device_id's tiles");
  app->callback([map, rec, cloud, name = app->get_name()] {
    if (map->count() + rec->count() + cloud->count() == 0) {
      throw CLI::RequiredError(name + ": one of --map, --recording, --cloud");
    }
  });
}

void add_colour_options(CLI::App* app, ColourOptions& colour, bool colormap_optional) {
  app->add_option("--colormap", colour.colormap,
                  colormap_optional
                      ? "Add RGB from this thermal colormap: iron, rainbow, grey (default: no RGB)"
                      : "Thermal colormap: iron, rainbow, grey")
      ->check([](const std::string& s) {
        try {
          mapio::parse_colormap(s);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      })
      ->capture_default_str();
  app->add_option(
         "--range", colour.range,
         "Temperatures the colormap spans, MIN:MAX in degC (a negative MIN as --range=-5:30); default:\n"
         "the 1st..99th percentile of the voxels")
      ->check([](const std::string& s) {
        try {
          parse_range(s);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      });
}

mapio::TemperatureRange parse_range(const std::string& text) {
  const auto colon = text.find(':');
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument("--range '" + text + "': " + why + " (expected MIN:MAX in degC, e.g. 5:35)");
  };
  if (colon == std::string::npos) throw fail("no ':'");
  const auto number = [&](const std::string& part) {
    std::size_t used = 0;
    double v = std::numeric_limits<double>::quiet_NaN();
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      throw fail("'" + part + "' is not a number");
    }
    if (used != part.size() || !std::isfinite(v)) throw fail("'" + part + "' is not a finite number");
    return v;
  };
  const double lo = number(text.substr(0, colon)), hi = number(text.substr(colon + 1));
  if (!(lo < hi)) throw fail("MIN must be below MAX");
  return {lo, hi};
}

LoadedMap load_map_for_command(const MapSource& source, const char* command) {
  LoadedMap map = load_map_input(source, [command](const std::string& line) {
    std::fprintf(stderr, "thermolio-analyze %s: %s\n", command, line.c_str());
  });
  for (const auto& note : map.notes)
    std::fprintf(stderr, "thermolio-analyze %s: note: %s\n", command, note.c_str());
  if (map.voxels.empty()) throw MapInputError(map.path + ": the " + map.kind + " holds no voxels");
  return map;
}

std::string describe_map(const LoadedMap& map) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& v : map.voxels) {
    if (!std::isfinite(v.temperature_c)) continue;
    lo = std::min(lo, double(v.temperature_c));
    hi = std::max(hi, double(v.temperature_c));
  }
  const mapio::TemperatureRange robust = mapio::robust_range(map.voxels);
  char buf[256];
  std::string voxels = std::to_string(map.voxels.size());
  for (int i = int(voxels.size()) - 3; i > 0; i -= 3) voxels.insert(std::size_t(i), ",");
  std::string text = voxels + " voxels";
  if (map.kind != "cloud") text += " (" + std::to_string(map.tiles) + " tiles)";
  text += " from " + map.path;
  if (!map.device_id.empty()) text += " (device " + map.device_id + ", session '" + map.session_id + "')";
  if (std::isfinite(lo)) {
    std::snprintf(buf, sizeof(buf), "; %.2f .. %.2f degC (1st-99th percentile %.2f .. %.2f)", lo, hi,
                  robust.min_c, robust.max_c);
    text += buf;
  } else {
    text += "; no finite temperature";
  }
  return text;
}

}  // namespace thermolio::analyze
