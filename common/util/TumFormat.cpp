#include "common/util/TumFormat.hpp"

#include <charconv>
#include <cstdio>

namespace thermolio::util {
namespace {

// The shortest decimal that reads back to the same double.
void append_shortest(std::string& out, double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  out.push_back(' ');
  out.append(buf, result.ec == std::errc() ? result.ptr : buf);
}

}  // namespace

std::string format_tum_stamp(int64_t stamp_ns) {
  const bool negative = stamp_ns < 0;
  const uint64_t magnitude = negative ? 0 - static_cast<uint64_t>(stamp_ns) : static_cast<uint64_t>(stamp_ns);
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%s%llu.%09llu", negative ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1000000000ULL),
                static_cast<unsigned long long>(magnitude % 1000000000ULL));
  return buf;
}

std::string format_tum_line(int64_t stamp_ns, double x_m, double y_m, double z_m, double qx, double qy, double qz,
                            double qw) {
  std::string line = format_tum_stamp(stamp_ns);
  for (double v : {x_m, y_m, z_m, qx, qy, qz, qw}) append_shortest(line, v);
  return line;
}

}  // namespace thermolio::util
