#include "sim/app/BlackbodySchedule.hpp"

#include "common/util/TextCells.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace thermolio::sim {
namespace {

constexpr std::size_t kMaxSetPoints = 1000;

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
  return util::parse_number_list(text, "--blackbody-set-points", kMaxSetPoints);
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
