#pragma once
// What `export` and `render` share on the command line: the map source (--map | --recording | --cloud,
// --device), --colormap and --range MIN:MAX, and the summary line they print about the input.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "clients/analyze/map/MapInput.hpp"
#include "common/mapio/Colormap.hpp"

namespace thermolio::analyze {

struct ColourOptions {
  std::string colormap = "iron";
  std::string range;  // "MIN:MAX" in degC, empty: robust 1st..99th percentile
};

// Registers --map, --recording, --cloud (exactly one, checked when parsed) and --device.
void add_map_source_options(CLI::App* app, MapSource& source);
void add_colour_options(CLI::App* app, ColourOptions& colour, bool colormap_optional);

// "MIN:MAX" -> range; throws MapInputError-free std::invalid_argument naming the text when malformed or
// MIN >= MAX.
mapio::TemperatureRange parse_range(const std::string& text);

// Loads the map, printing progress to stderr; an empty map is an input error naming the file.
LoadedMap load_map_for_command(const MapSource& source, const char* command);

// "12,345 voxels (87 tiles) from map.tlmap; 11.8 .. 31.2 degC (1st-99th percentile 12.3 .. 30.1)".
std::string describe_map(const LoadedMap& map);

}  // namespace thermolio::analyze
