// Bytes -> a session-to-reference transform (epochs::parse_transform_json): whatever is no rigid 4x4 transform
// is a TransformFileError and nothing else; what parses is a proper rotation (orthonormal, determinant +1)
// with a finite translation.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "clients/analyze/epochs/TransformFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace thermolio::analyze::epochs;
  Eigen::Isometry3d t;
  try {
    t = parse_transform_json(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const TransformFileError&) {
    return 0;
  }
  const Eigen::Matrix3d r = t.linear();
  if (!((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9) ||
      !(std::abs(r.determinant() - 1.0) < 1e-9) || !t.translation().allFinite())
    __builtin_trap();
  return 0;
}
