// Bytes -> SessionManifest (parse_manifest, what load_session reads a session.json with): whatever is no
// manifest is a SessionError and nothing else; a manifest that parses survives to_json and parses again to
// the same fields.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "common/session/SessionManifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace thermolio::session;
  SessionManifest m;
  try {
    m = parse_manifest(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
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
