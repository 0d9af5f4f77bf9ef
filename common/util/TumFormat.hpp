#pragma once
// The TUM trajectory text format (`t x y z qx qy qz qw`, t in seconds, '#' comments): the project's one
// writer and one reader. Written with every nanosecond of the stamp and each number in its shortest exact
// decimal form, so the simulator's ground truth and the daemon's estimate always compare at the same
// precision; read back with the stamp as exact integer nanoseconds (a double holds a UTC epoch stamp only to
// ~0.2 us, too coarse to interpolate 200 Hz truth).
#include <cstdint>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace thermolio::util {

// Seconds with exactly nine decimals, by integer arithmetic: a double holds ~16 digits, an epoch stamp in
// seconds with nanoseconds needs 19.
std::string format_tum_stamp(int64_t stamp_ns);

// One line without its newline: the stamp, the position (m) and the unit quaternion (x, y, z, w).
std::string format_tum_line(int64_t stamp_ns, double x_m, double y_m, double z_m, double qx, double qy, double qz,
                            double qw);

// Seconds as written in TUM files to nanoseconds. Plain decimals ("1700000000.123456789", "-3", "5.")
// are parsed digit by digit, exactly (decimals beyond the ninth are rounded); other notations ("1.7e9")
// through long double. nullopt when the text is not a finite number or does not fit int64 ns.
std::optional<int64_t> parse_tum_stamp_ns(std::string_view text);

// One pose line as read: the numbers as written (the quaternion is within 1e-3 of unit norm, not yet
// normalised: the caller normalises it in its own quaternion type).
struct TumLine {
  int64_t stamp_ns = 0;
  double x_m = 0, y_m = 0, z_m = 0;
  double qx = 0, qy = 0, qz = 0, qw = 1;
};

// A file that is not TUM: the message is "NAME:LINE: why" or "NAME: why".
class TumFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads every pose line of a TUM stream (fields separated by spaces, tabs or commas; blank lines and
// '#' comments skipped; CRLF accepted). Throws TumFormatError for a line without eight numbers, a
// quaternion whose norm is off 1 by more than 1e-3 (estimators often write float precision), a stamp not
// after the previous line's, a read error, or no pose at all.
std::vector<TumLine> parse_tum(std::istream& in, const std::string& name);
// The same from a file; also throws TumFormatError when it is a folder or cannot be opened.
std::vector<TumLine> read_tum_file(const std::string& path);

}  // namespace thermolio::util
