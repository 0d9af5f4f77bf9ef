#pragma once
// A quantity that repeats every day: given as (hour of day, value) points, evaluated at any hour by a
// periodic monotone cubic (Fritsch-Carlson tangents, wrapping from the last point to the first through
// midnight). Monotone means no overshoot: between two points the curve stays between their values, so a
// curve of surface temperatures never invents a peak nobody wrote down.
#include <memory>
#include <utility>
#include <vector>

namespace thermolio::config {
struct KeyKind;
}

namespace thermolio::sim {

class DiurnalCurve {
 public:
  struct Point {
    double hour;   // time of day in hours, [0, 24)
    double value;  // e.g. degrees Celsius
  };

  // A constant curve.
  explicit DiurnalCurve(double constant = 0.0);
  // Throws std::invalid_argument when points is empty, an hour is outside [0, 24) or repeated, or a value
  // is not finite. Points may come in any order.
  explicit DiurnalCurve(std::vector<Point> points);

  // Value at a time of day in hours; any finite hour (wraps modulo 24).
  double at(double hour) const;

  // Over the whole day (sampled every minute): used to tell day-time heating from night-time cooling.
  double mean() const { return mean_; }
  double minimum() const { return min_; }
  double maximum() const { return max_; }
  const std::vector<Point>& points() const { return points_; }

 private:
  std::vector<Point> points_;
  std::vector<double> tangents_;  // dvalue/dhour at each point
  double mean_ = 0.0, min_ = 0.0, max_ = 0.0;
};

// How a scene file gives a curve (config::custom_key): a number (a constant), or a list of [hour, value]
// pairs, hours in [0, 24) each given once and values in [min_value, max_value].
std::shared_ptr<const config::KeyKind> diurnal_curve_key(double min_value, double max_value);

}  // namespace thermolio::sim
