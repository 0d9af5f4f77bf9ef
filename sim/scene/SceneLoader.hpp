#pragma once
// Reads a scene YAML file (format: sim/scenes/README.md) into a SceneDescription. Every key is checked:
// an unknown key, a value of the wrong type or out of range, a duplicate or unknown name, or a mesh file
// that does not exist throws SceneError naming the file and the key.
#include <string>
#include <string_view>

#include "sim/scene/SceneDescription.hpp"

namespace thermolio::sim {

SceneDescription load_scene_description(const std::string& path);
// From text; relative mesh paths resolve against base_dir, messages name `source`.
SceneDescription parse_scene_description(std::string_view yaml_text, const std::string& source,
                                         const std::string& base_dir);

// A shipped scene by name ("overpass", "hall") or a path: names resolve to <sim/scenes>/<name>.yaml in the
// source tree (THERMOLIO_SCENE_DIR overrides the folder). Anything with a '/' or ending in .yaml is a path.
std::string resolve_scene_path(const std::string& name_or_path);

}  // namespace thermolio::sim
