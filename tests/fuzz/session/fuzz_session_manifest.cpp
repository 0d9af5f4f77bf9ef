// Bytes -> JSON -> SessionManifest: malformed JSON is nlohmann's parse_error, a malformed manifest
// SessionError; a manifest that parses must survive to_json and parse again to the same fields.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "common/session/SessionManifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace thermolio::session;
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error&) {
    return 0;
  }
  SessionManifest m;
  try {
    m = manifest_from_json(j, "fuzz");
  } catch (const SessionError&) {
    return 0;
  }
  const SessionManifest again = manifest_from_json(nlohmann::json::parse(to_json(m).dump()), "fuzz again");
  if (again.device_id != m.device_id || again.start_ns != m.start_ns || again.end_ns != m.end_ns ||
      again.files != m.files || again.map_voxels != m.map_voxels) {
    __builtin_trap();
  }
  return 0;
}
