#include "sim/scene/DiurnalCurve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/config/Key.hpp"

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

namespace thermolio::sim {
namespace {

class DiurnalCurveKind final : public config::KeyKind {
 public:
  DiurnalCurveKind(double min, double max) : min_(min), max_(max) {}
  std::string type() const override { return "number or list of [hour, value] pairs"; }
  std::string allowed() const override {
    return "values " + config::format_value(min_) + " .. " + config::format_value(max_) + ", hours 0 .. <24";
  }
  bool is_list() const override { return true; }
  std::string item_type() const override { return "pair"; }
  std::string format(const void* field) const override {
    const auto& curve = *static_cast<const DiurnalCurve*>(field);
    if (curve.points().size() == 1 && curve.points()[0].hour == 0.0)
      return config::format_value(curve.points()[0].value);
    std::string s = "[";
    for (const auto& p : curve.points())
      s += (s.size() > 1 ? ", [" : "[") + config::format_value(p.hour) + ", " +
           config::format_value(p.value) + "]";
    return s + "]";
  }
  std::string assign_scalar(void* field, const std::string& text) const override {
    const auto v = config::parse_scalar<double>(text);
    if (!v) return "expected a " + type();
    if (std::string why = value_refusal(*v); !why.empty()) return why;
    *static_cast<DiurnalCurve*>(field) = DiurnalCurve(*v);
    return "";
  }
  std::string assign_list(void*, const std::vector<std::string>&, std::size_t*) const override {
    return "expected a " + type();
  }
  bool takes_rows() const override { return true; }
  std::string assign_rows(void* field, const std::vector<std::vector<std::string>>& rows,
                          std::size_t* bad_row) const override {
    std::vector<DiurnalCurve::Point> points;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      *bad_row = i;
      if (rows[i].size() != 2) return "expected a pair [hour, value]";
      const auto hour = config::parse_scalar<double>(rows[i][0]);
      const auto value = config::parse_scalar<double>(rows[i][1]);
      if (!hour || !value) return "expected a pair of numbers [hour, value]";
      if (!(*hour >= 0.0 && *hour < kDayH))
        return "hour " + config::format_value(*hour) + " is out of range; allowed 0 .. <24";
      for (const auto& p : points) {
        if (p.hour == *hour) return "hour " + config::format_value(*hour) + " is given twice";
      }
      if (std::string why = value_refusal(*value); !why.empty()) return why;
      points.push_back({*hour, *value});
    }
    *bad_row = rows.size();
    *static_cast<DiurnalCurve*>(field) = DiurnalCurve(std::move(points));
    return "";
  }
  std::string refusal(const void* field) const override {
    for (const auto& p : static_cast<const DiurnalCurve*>(field)->points()) {
      if (std::string why = value_refusal(p.value); !why.empty()) return why;
    }
    return "";
  }

 private:
  double min_, max_;
  std::string value_refusal(double v) const {
    if (v >= min_ && v <= max_) return "";
    return "value " + config::format_value(v) + " is out of range; allowed " + config::format_value(min_) +
           " .. " + config::format_value(max_);
  }
};

}  // namespace

std::shared_ptr<const config::KeyKind> diurnal_curve_key(double min_value, double max_value) {
  return std::make_shared<DiurnalCurveKind>(min_value, max_value);
}

}  // namespace thermolio::sim
