#pragma once
// The TUM trajectory text format (`t x y z qx qy qz qw`, t in seconds), written with every nanosecond of the
// stamp and each number in its shortest exact decimal form. One writer for the simulator's ground truth and
// the daemon's estimate, so the two files always compare at the same precision.
#include <cstdint>
#include <string>

namespace thermolio::util {

// Seconds with exactly nine decimals, by integer arithmetic: a double holds ~16 digits, an epoch stamp in
// seconds with nanoseconds needs 19.
std::string format_tum_stamp(int64_t stamp_ns);

// One line without its newline: the stamp, the position (m) and the unit quaternion (x, y, z, w).
std::string format_tum_line(int64_t stamp_ns, double x_m, double y_m, double z_m, double qx, double qy, double qz,
                            double qw);

}  // namespace thermolio::util
