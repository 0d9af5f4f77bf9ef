// libFuzzer target: arbitrary text as a rig file through rig::RigCalibration::from_yaml (the strict YAML
// reader, every key's type and range check, validate()). A ConfigError (a std::runtime_error naming the
// source and key) is a fine outcome; a crash, sanitizer report, leak, hang or other exception type is not.
// What reads back must also write out and read back again to the same numbers: a rig the daemon accepted
// is one it can save (calib-apply writes it to disk before putting it in force). Rotations are written as
// quaternions, so they come back within rounding, not bit for bit: 1e-9 in every matrix element.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "common/rig/RigCalibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  thermolio::rig::RigCalibration rig;
  try {
    rig = thermolio::rig::RigCalibration::from_yaml(text, "fuzz.yaml");
  } catch (const std::runtime_error&) {
    return 0;
  }
  const auto again = thermolio::rig::RigCalibration::from_yaml(rig.to_yaml(), "fuzz.yaml written back");
  if (!thermolio::rig::approx_equal(rig, again, 1e-9)) __builtin_trap();
  return 0;
}
