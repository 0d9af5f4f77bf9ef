// libFuzzer target: arbitrary bytes as a PLY file through mapio::parse_ply (header, ascii and binary bodies
// of either byte order, list properties, skipped elements). A std::runtime_error naming the input is a fine
// outcome; a crash, sanitizer report, leak or unbounded allocation is not.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "common/mapio/PlyReader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto cloud = thermolio::mapio::parse_ply(std::span(data, size), "fuzz.ply");
    double sum = 0;
    for (const auto& v : cloud.voxels)
      sum += v.temperature_c + v.position_m.x() + static_cast<double>(v.first_ns);
    if (sum == 1.2345e300 && cloud.rgb.size() == 7)
      __builtin_trap();  // keeps the work from being optimised away
  } catch (const std::runtime_error&) {
  }
  return 0;
}
