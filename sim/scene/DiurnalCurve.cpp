#include "sim/scene/DiurnalCurve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::sim {
namespace {
constexpr double kDayH = 24.0;

double wrap_hour(double hour) {
  double h = std::fmod(hour, kDayH);
  if (h < 0.0) h += kDayH;
  return h;
}
}  // namespace

DiurnalCurve::DiurnalCurve(double constant)
    : points_{{0.0, constant}}, tangents_{0.0}, mean_(constant), min_(constant), max_(constant) {}

DiurnalCurve::DiurnalCurve(std::vector<Point> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("diurnal curve: no points");
  for (const Point& p : points_) {
    if (!(p.hour >= 0.0 && p.hour < kDayH))
      throw std::invalid_argument("diurnal curve: hour " + std::to_string(p.hour) + " is outside [0, 24)");
    if (!std::isfinite(p.value)) throw std::invalid_argument("diurnal curve: value is not finite");
  }
  std::sort(points_.begin(), points_.end(), [](const Point& a, const Point& b) { return a.hour < b.hour; });
  for (std::size_t i = 1; i < points_.size(); ++i)
    if (points_[i].hour == points_[i - 1].hour)
      throw std::invalid_argument("diurnal curve: hour " + std::to_string(points_[i].hour) + " given twice");

  // Fritsch-Carlson on a periodic sequence: secant slopes between neighbours (wrapping through midnight),
  // tangent 0 at local extrema, else the harmonic mean of the two secants (which keeps the cubic monotone).
  const std::size_t n = points_.size();
  tangents_.assign(n, 0.0);
  if (n >= 2) {
    std::vector<double> secant(n);  // slope from point i to point i+1 (mod n)
    for (std::size_t i = 0; i < n; ++i) {
      const Point& a = points_[i];
      const Point& b = points_[(i + 1) % n];
      double dh = b.hour - a.hour;
      if (dh <= 0.0) dh += kDayH;
      secant[i] = (b.value - a.value) / dh;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double before = secant[(i + n - 1) % n];
      const double after = secant[i];
      tangents_[i] = (before * after <= 0.0) ? 0.0 : 2.0 * before * after / (before + after);
    }
  }
  double sum = 0.0;
  min_ = max_ = at(0.0);
  constexpr int kSamples = 1440;
  for (int i = 0; i < kSamples; ++i) {
    const double v = at(kDayH * i / kSamples);
    sum += v;
    min_ = std::min(min_, v);
    max_ = std::max(max_, v);
  }
  mean_ = sum / kSamples;
}

double DiurnalCurve::at(double hour) const {
  const std::size_t n = points_.size();
  if (n == 1) return points_[0].value;
  const double h = wrap_hour(hour);
  // The interval [points_[i], points_[i+1]) holding h; before the first point it is the wrapped interval
  // from the last point.
  auto it = std::upper_bound(points_.begin(), points_.end(), h,
                             [](double x, const Point& p) { return x < p.hour; });
  const std::size_t next = (it == points_.end()) ? 0 : static_cast<std::size_t>(it - points_.begin());
  const std::size_t prev = (next + n - 1) % n;
  const Point& a = points_[prev];
  const Point& b = points_[next];
  double dh = b.hour - a.hour;
  if (dh <= 0.0) dh += kDayH;
  double x = h - a.hour;
  if (x < 0.0) x += kDayH;
  const double s = x / dh;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * a.value + (s3 - 2 * s2 + s) * dh * tangents_[prev] +
         (-2 * s3 + 3 * s2) * b.value + (s3 - s2) * dh * tangents_[next];
}

}  // namespace thermolio::sim
