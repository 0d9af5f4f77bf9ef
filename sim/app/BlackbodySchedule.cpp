#include "sim/app/BlackbodySchedule.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace thermolio::sim {
namespace {

constexpr std::size_t kMaxSetPoints = 1000;

double number(const std::string& text, const std::string& whole) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v))
    throw std::invalid_argument("--blackbody-set-points '" + whole + "': '" + text + "' is not a number");
  return v;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void BlackbodyOptions::validate() const {
  require(set_points_c.size() <= kMaxSetPoints, "--blackbody-set-points: at most 1000 set points");
  for (double t : set_points_c)
    require(std::isfinite(t) && t > -60.0 && t < 200.0, "--blackbody-set-points: " + std::to_string(t) +
                                                            " C is outside -60..200 C");
  require(std::isfinite(dwell_s) && dwell_s > 0.0 && dwell_s <= 86400.0, "--blackbody-dwell-s must be in (0, 86400]");
  require(std::isfinite(time_constant_s) && time_constant_s > 0.0 && time_constant_s <= 86400.0,
          "--blackbody-time-constant-s must be in (0, 86400]");
  require(source_emissivity > 0.0 && source_emissivity <= 1.0, "--blackbody-emissivity must be in (0, 1]");
  require(std::isfinite(ambient_temperature_c) && ambient_temperature_c > -60.0 && ambient_temperature_c < 200.0,
          "--blackbody-ambient-c must be in -60..200 C");
}

std::vector<double> parse_blackbody_set_points(const std::string& text) {
  std::vector<double> out;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    const auto first = item.find(':');
    if (first == std::string::npos) {
      out.push_back(number(item, text));
    } else {
      const auto second = item.find(':', first + 1);
      require(second != std::string::npos && item.find(':', second + 1) == std::string::npos,
              "--blackbody-set-points '" + text + "': '" + item + "' is not from:step:to");
      const double from = number(item.substr(0, first), text);
      const double step = number(item.substr(first + 1, second - first - 1), text);
      const double to = number(item.substr(second + 1), text);
      require(step > 0.0 && to >= from, "--blackbody-set-points '" + text + "': '" + item +
                                            "' needs a positive step and to >= from");
      require((to - from) / step < double(kMaxSetPoints), "--blackbody-set-points: at most 1000 set points");
      // By index, not by accumulating the step: 30:0.1:31 ends exactly at 31.
      for (std::size_t k = 0; from + double(k) * step <= to + 1e-9 * step; ++k) out.push_back(from + double(k) * step);
    }
    require(out.size() <= kMaxSetPoints, "--blackbody-set-points: at most 1000 set points");
  }
  require(!out.empty(), "--blackbody-set-points '" + text + "': no set point");
  return out;
}

std::vector<BlackbodySetPoint> blackbody_schedule(const BlackbodyOptions& o) {
  std::vector<BlackbodySetPoint> out;
  for (std::size_t k = 0; k < o.set_points_c.size(); ++k)
    out.push_back({double(k) * o.dwell_s, double(k + 1) * o.dwell_s, o.set_points_c[k]});
  return out;
}

double blackbody_schedule_end_s(const BlackbodyOptions& o) { return double(o.set_points_c.size()) * o.dwell_s; }

double blackbody_set_point_at(const BlackbodyOptions& o, double t_s) {
  if (o.set_points_c.empty()) throw std::logic_error("blackbody_set_point_at: blackbody mode is off");
  const double k = std::floor(t_s / o.dwell_s);
  if (!(k > 0.0)) return o.set_points_c.front();
  if (k >= double(o.set_points_c.size())) return o.set_points_c.back();
  return o.set_points_c[std::size_t(k)];
}

std::string blackbody_schedule_csv(const BlackbodyOptions& o, std::int64_t epoch_ns) {
  std::string out = "start_s,end_s,temperature_c,start_utc_ns,end_utc_ns\n";
  char line[160];
  for (const BlackbodySetPoint& s : blackbody_schedule(o)) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.4f,%lld,%lld\n", s.start_s, s.end_s, s.temperature_c,
                  static_cast<long long>(epoch_ns + std::llround(s.start_s * 1e9)),
                  static_cast<long long>(epoch_ns + std::llround(s.end_s * 1e9)));
    out += line;
  }
  return out;
}

}  // namespace thermolio::sim
