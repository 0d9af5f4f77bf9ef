#include "sim/scene/SolarPosition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace thermolio::sim {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

void validate(const SiteLocation& l, double time_of_day_h) {
  if (!(l.latitude_deg >= -90.0 && l.latitude_deg <= 90.0))
    throw std::invalid_argument("solar position: latitude_deg must be in [-90, 90]");
  if (l.day_of_year < 1 || l.day_of_year > 366)
    throw std::invalid_argument("solar position: day_of_year must be in 1..366");
  if (l.year < 1901 || l.year > 2099) throw std::invalid_argument("solar position: year must be in 1901..2099");
  if (!std::isfinite(l.longitude_deg) || !std::isfinite(l.utc_offset_h) || !std::isfinite(time_of_day_h) ||
      !std::isfinite(l.world_x_bearing_deg))
    throw std::invalid_argument("solar position: longitude, utc offset, bearing and time must be finite");
}

// Days from J2000.0 (2000-01-01 12:00 UT) at a time of day in the location's zone.
double days_since_j2000(const SiteLocation& l, double time_of_day_h) {
  // Julian day number of 1 January (Fliegel & Van Flandern, integer division as in C).
  const int y = l.year, m = 1, d = 1;
  const long jdn = (1461L * (y + 4800 + (m - 14) / 12)) / 4 + (367L * (m - 2 - 12 * ((m - 14) / 12))) / 12 -
                   (3L * ((y + 4900 + (m - 14) / 12) / 100)) / 4 + d - 32075;
  const double utc_h = time_of_day_h - l.utc_offset_h;
  return static_cast<double>(jdn) - 0.5 + (l.day_of_year - 1) + utc_h / 24.0 - 2451545.0;
}

// The Astronomical Almanac's low-precision sun (about 0.01 deg in 1950..2050): equation of time in
// minutes and declination in radians.
void almanac_sun(double n, double& eqtime_min, double& decl_rad) {
  const double mean_longitude_deg = std::fmod(280.460 + 0.9856474 * n, 360.0);
  const double anomaly = std::fmod(357.528 + 0.9856003 * n, 360.0) * kDeg;
  const double lambda = (mean_longitude_deg + 1.915 * std::sin(anomaly) + 0.020 * std::sin(2 * anomaly)) * kDeg;
  const double epsilon = (23.439 - 4.0e-7 * n) * kDeg;
  decl_rad = std::asin(std::sin(epsilon) * std::sin(lambda));
  const double right_ascension_deg =
      std::atan2(std::cos(epsilon) * std::sin(lambda), std::cos(lambda)) / kDeg;
  double diff_deg = std::fmod(mean_longitude_deg - right_ascension_deg, 360.0);
  if (diff_deg > 180.0) diff_deg -= 360.0;
  if (diff_deg < -180.0) diff_deg += 360.0;
  eqtime_min = 4.0 * diff_deg;
}
}  // namespace

SunPosition solar_position(const SiteLocation& l, double time_of_day_h) {
  validate(l, time_of_day_h);
  double eqtime_min = 0.0, decl = 0.0;
  almanac_sun(days_since_j2000(l, time_of_day_h), eqtime_min, decl);
  const double true_solar_min =
      time_of_day_h * 60.0 + eqtime_min + 4.0 * l.longitude_deg - 60.0 * l.utc_offset_h;
  const double hour_angle = (true_solar_min / 4.0 - 180.0) * kDeg;  // positive in the afternoon
  const double lat = l.latitude_deg * kDeg;

  // Sun direction in east-north-up.
  const double east = -std::cos(decl) * std::sin(hour_angle);
  const double north = std::sin(decl) * std::cos(lat) - std::cos(decl) * std::sin(lat) * std::cos(hour_angle);
  const double up = std::sin(decl) * std::sin(lat) + std::cos(decl) * std::cos(lat) * std::cos(hour_angle);

  SunPosition s;
  s.declination_deg = decl / kDeg;
  s.elevation_deg = std::asin(std::clamp(up, -1.0, 1.0)) / kDeg;
  double az = std::atan2(east, north) / kDeg;
  if (az < 0.0) az += 360.0;
  s.azimuth_deg = az;
  // World x has bearing b, world y bearing b - 90 (z up, right-handed).
  const double b = l.world_x_bearing_deg * kDeg;
  s.direction_world = Eigen::Vector3d(east * std::sin(b) + north * std::cos(b),
                                      -east * std::cos(b) + north * std::sin(b), up)
                          .normalized();
  if (s.elevation_deg > 0.0) {
    const double zenith_deg = 90.0 - s.elevation_deg;
    const double air_mass =
        1.0 / (std::cos(zenith_deg * kDeg) + 0.50572 * std::pow(96.07995 - zenith_deg, -1.6364));
    // Meinel: I = I0 * 0.7^(AM^0.678); relative to AM = 1.
    s.relative_irradiance = std::pow(0.7, std::pow(air_mass, 0.678) - 1.0);
  }
  return s;
}

double solar_noon_h(const SiteLocation& l) {
  validate(l, 12.0);
  // The equation of time barely changes within a day: two fixed-point steps are exact to well under a second.
  double noon_h = 12.0;
  for (int i = 0; i < 3; ++i) {
    double eqtime_min = 0.0, decl = 0.0;
    almanac_sun(days_since_j2000(l, noon_h), eqtime_min, decl);
    noon_h = (720.0 - 4.0 * l.longitude_deg - eqtime_min) / 60.0 + l.utc_offset_h;
  }
  return noon_h;
}

}  // namespace thermolio::sim
