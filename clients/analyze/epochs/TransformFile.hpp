#pragma once
// A rigid transform between two sessions' frames as `thermolio-analyze align --json` prints it:
//
//   {"transform": [[r00, r01, r02, tx], [r10, r11, r12, ty], [r20, r21, r22, tz], [0, 0, 0, 1]],
//    "fitness": 0.93, ...}
//
// `transform` maps points of the session's frame into the reference's (p_ref = T p_session), metres. Other
// keys are ignored.
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <string_view>

namespace thermolio::analyze::epochs {

// A transform file that is missing, not JSON, or holds no rigid 4x4 `transform`; the message names the file.
class TransformFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses the JSON text; `source` names it in errors ("b.json: transform row 2 has 3 numbers, want 4"). The
// rotation must be orthonormal with determinant +1 within 1e-4 (what six printed decimals keep) and the
// last row 0 0 0 1; it is re-orthonormalised, so printing's rounding does not scale the map.
Eigen::Isometry3d parse_transform_json(std::string_view text, const std::string& source);

// Reads and parses the file at `path`.
Eigen::Isometry3d read_transform_file(const std::string& path);

}  // namespace thermolio::analyze::epochs
