#pragma once
// A piecewise quintic Hermite spline: at each knot the value, first and second derivative are given, so
// the curve is C2 (position, velocity and acceleration continuous) and each piece depends only on its two
// knots. Before the first knot and after the last the spline holds the end value with zero derivatives,
// which is smooth (C2) only when the end knots have zero first and second derivatives.
#include <vector>

#include "sim/trajectory/Jet.hpp"

namespace thermolio::sim {

struct SplineKnot {
  double t_s = 0.0;
  double value = 0.0;
  double d1 = 0.0;  // per second
  double d2 = 0.0;  // per second^2
};

struct SplineValue {
  Jet jet;          // value and derivatives 1..3
  double d4 = 0.0;  // fourth derivative (for a velocity jet: its third derivative)
};

class QuinticSpline {
 public:
  QuinticSpline() = default;
  // Knots with strictly increasing times (at least one). Throws std::invalid_argument otherwise.
  explicit QuinticSpline(std::vector<SplineKnot> knots);

  SplineValue at(double t_s) const;
  // The piece index holding t_s (clamped to 0 .. pieces-1), -1 when there is a single knot.
  int piece_of(double t_s) const;
  const std::vector<SplineKnot>& knots() const { return knots_; }

 private:
  std::vector<SplineKnot> knots_;
  std::vector<double> coefficients_;  // 6 per piece, in the normalised parameter s = (t - t0) / h
};

}  // namespace thermolio::sim
