#include "sim/trajectory/QuinticSpline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace thermolio::sim {

QuinticSpline::QuinticSpline(std::vector<SplineKnot> knots) : knots_(std::move(knots)) {
  if (knots_.empty()) throw std::invalid_argument("QuinticSpline: no knots");
  for (std::size_t i = 0; i < knots_.size(); ++i) {
    const SplineKnot& k = knots_[i];
    if (!std::isfinite(k.t_s) || !std::isfinite(k.value) || !std::isfinite(k.d1) || !std::isfinite(k.d2)) {
      throw std::invalid_argument("QuinticSpline: knot " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(k.t_s > knots_[i - 1].t_s)) {
      throw std::invalid_argument("QuinticSpline: knot times must increase (knot " + std::to_string(i) + ")");
    }
  }
  for (std::size_t i = 0; i + 1 < knots_.size(); ++i) {
    const SplineKnot& a = knots_[i];
    const SplineKnot& b = knots_[i + 1];
    const double h = b.t_s - a.t_s;
    // Hermite data in the normalised parameter: derivatives scale by h and h^2.
    const double dp = b.value - a.value;
    const double v0 = a.d1 * h, v1 = b.d1 * h;
    const double a0 = a.d2 * h * h, a1 = b.d2 * h * h;
    coefficients_.insert(coefficients_.end(),
                         {a.value, v0, 0.5 * a0, 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1,
                          -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1,
                          6.0 * dp - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1});
  }
}

int QuinticSpline::piece_of(double t_s) const {
  if (knots_.size() < 2) return -1;
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t_s,
                                   [](double t, const SplineKnot& k) { return t < k.t_s; });
  const int index = static_cast<int>(it - knots_.begin()) - 1;
  return std::clamp(index, 0, static_cast<int>(knots_.size()) - 2);
}

SplineValue QuinticSpline::at(double t_s) const {
  if (knots_.size() == 1 || t_s <= knots_.front().t_s) return {Jet::constant(knots_.front().value), 0.0};
  if (t_s >= knots_.back().t_s) return {Jet::constant(knots_.back().value), 0.0};
  const int i = piece_of(t_s);
  const double t0 = knots_[i].t_s;
  const double h = knots_[i + 1].t_s - t0;
  const double s = (t_s - t0) / h;
  const double* c = &coefficients_[6 * static_cast<std::size_t>(i)];
  // Horner for the value and each derivative in s, then the chain rule d/dt = (1/h) d/ds.
  const double p = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
  const double p1 = c[1] + s * (2 * c[2] + s * (3 * c[3] + s * (4 * c[4] + s * 5 * c[5])));
  const double p2 = 2 * c[2] + s * (6 * c[3] + s * (12 * c[4] + s * 20 * c[5]));
  const double p3 = 6 * c[3] + s * (24 * c[4] + s * 60 * c[5]);
  const double p4 = 24 * c[4] + s * 120 * c[5];
  const double r = 1.0 / h;
  return {{p, p1 * r, p2 * r * r, p3 * r * r * r}, p4 * r * r * r * r};
}

}  // namespace thermolio::sim
