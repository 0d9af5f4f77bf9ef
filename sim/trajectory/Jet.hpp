#pragma once
// A scalar function of time with its first three time derivatives, and the arithmetic that carries them
// through (product rule, Faa di Bruno for composition to third order). The trajectory builds position and
// attitude from such pieces so that velocity, acceleration and angular velocity are exact derivatives of
// the pose, not finite differences of it.
#include <cmath>

namespace thermolio::sim {

struct Jet {
  double v = 0.0;   // value
  double d1 = 0.0;  // first derivative
  double d2 = 0.0;  // second
  double d3 = 0.0;  // third

  static Jet constant(double value) { return {value, 0.0, 0.0, 0.0}; }
};

inline Jet operator+(const Jet& a, const Jet& b) {
  return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2, a.d3 + b.d3};
}
inline Jet operator-(const Jet& a, const Jet& b) {
  return {a.v - b.v, a.d1 - b.d1, a.d2 - b.d2, a.d3 - b.d3};
}
inline Jet operator-(const Jet& a) { return {-a.v, -a.d1, -a.d2, -a.d3}; }
inline Jet operator*(double k, const Jet& a) { return {k * a.v, k * a.d1, k * a.d2, k * a.d3}; }
inline Jet operator*(const Jet& a, const Jet& b) {
  return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2.0 * a.d1 * b.d1 + a.v * b.d2,
          a.d3 * b.v + 3.0 * a.d2 * b.d1 + 3.0 * a.d1 * b.d2 + a.v * b.d3};
}

// f(g(t)) given f and its first three derivatives at g(t).
inline Jet compose(double f0, double f1, double f2, double f3, const Jet& g) {
  return {f0, f1 * g.d1, f2 * g.d1 * g.d1 + f1 * g.d2,
          f3 * g.d1 * g.d1 * g.d1 + 3.0 * f2 * g.d1 * g.d2 + f1 * g.d3};
}

inline Jet sin(const Jet& g) {
  const double s = std::sin(g.v), c = std::cos(g.v);
  return compose(s, c, -s, -c, g);
}
inline Jet cos(const Jet& g) {
  const double s = std::sin(g.v), c = std::cos(g.v);
  return compose(c, -s, -c, s, g);
}
// 1 / g; g must not be zero.
inline Jet reciprocal(const Jet& g) {
  const double r = 1.0 / g.v;
  return compose(r, -r * r, 2.0 * r * r * r, -6.0 * r * r * r * r, g);
}
inline Jet operator/(const Jet& a, const Jet& b) { return a * reciprocal(b); }

// The time derivative as a jet. Its third derivative is unknown (it would need a fourth) and set to zero,
// so only .v, .d1 and .d2 of the result are meaningful.
inline Jet derivative(const Jet& a) { return {a.d1, a.d2, a.d3, 0.0}; }

}  // namespace thermolio::sim
