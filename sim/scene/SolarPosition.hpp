#pragma once
// Where the sun is: the Astronomical Almanac's low-precision solar coordinates (declination and equation
// of time to about 0.01 deg / 0.1 min for 1950-2050; Spencer's popular Fourier series is 0.2 deg off in
// July), then the hour angle from the site's longitude and time zone. No atmospheric refraction. Plus the clear-sky fall-off of direct sunlight with air mass
// (Meinel's model on the Kasten-Young air mass) so a low sun heats less than a high one.
#include <Eigen/Core>

#include "common/config/Key.hpp"

namespace thermolio::sim {

struct SiteLocation {
  // North positive (Suzhou).
  double latitude_deg =
      config::key(&latitude_deg, "latitude_deg", 31.3, {-90.0, 90.0}, "Latitude, deg north");
  // East positive.
  double longitude_deg =
      config::key(&longitude_deg, "longitude_deg", 120.7, {-180.0, 180.0}, "Longitude, deg east");
  int day_of_year = config::key(&day_of_year, "day_of_year", 200, {1, 366}, "Day of the year (200: 19 July)");
  // Moves the sun by less than 0.2 deg from year to year.
  int year = config::key(&year, "year", 2026, {1901, 2099}, "Year");
  // Time zone of the times of day used everywhere in a scene (hours east of UTC). China Standard Time is
  // UTC+8; longitude / 15 makes times of day local mean solar time.
  double utc_offset_h = config::key(&utc_offset_h, "utc_offset_h", 8.0, {-14.0, 14.0},
                                    "Time zone of the times of day, h east of UTC");
  // Compass bearing (degrees clockwise from north) of the world +x axis; 90 = world x east, y north.
  double world_x_bearing_deg = config::key(&world_x_bearing_deg, "world_x_bearing_deg", 90.0, {-360.0, 360.0},
                                           "Compass bearing of world +x, deg clockwise from north");
};

struct SunPosition {
  double elevation_deg = 0.0;   // above the horizon; negative at night
  double azimuth_deg = 0.0;     // compass bearing, clockwise from north
  double declination_deg = 0.0;
  Eigen::Vector3d direction_world = Eigen::Vector3d::UnitZ();  // unit vector towards the sun, world frame
  // Direct sunlight relative to a sun at the zenith, 0 below the horizon (clear sky, air-mass model).
  double relative_irradiance = 0.0;
};

// Throws std::invalid_argument when the latitude is outside [-90, 90], the day outside 1..366 or a value
// is not finite.
SunPosition solar_position(const SiteLocation& location, double time_of_day_h);

// The time of day (in the location's time zone) at which the sun is highest.
double solar_noon_h(const SiteLocation& location);

}  // namespace thermolio::sim
