#pragma once
// A radiometric model that holds over the whole working range (issue 6: -10..70 C) and still fits inside
// RadiometricParameters, so the rig file and fusion use it unchanged: an EFFECTIVE BAND. DN = K L_[a,b](T)
// + B where the rectangular band's edges a, b are fitted together with K and B.
//
// Why it works: over 30..50 C any band gives a nearly linear L(T), so the paper's fit cannot see that the
// camera's real response (soft edges, a detector that peaks near 10 um) is not 8-14 um; outside its range
// the curvature of L(T) differs and the error grows (0.3..1 K at -20 / 80 C for the simulated camera). Over a
// wide range the curvature is measured, and a band whose L(T) has the same shape (the two edges set the
// effective centre and width of the response) reproduces it to a few mK.
//
// Solve: variable projection. For given edges, K and B are a weighted linear least squares (weights
// 1 / dL/dT so every set point counts in kelvin); the edges are found by Levenberg-Marquardt on the
// residuals in kelvin, with a numerical Jacobian (central differences of the band quadrature).
#include <string>
#include <vector>

#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::calib {

struct EffectiveBandFitConfig {
  // Start of the search (the nominal band; template_parameters' band when NaN).
  double initial_band_min_um = 8.0;
  double initial_band_max_um = 14.0;
  // The edges stay inside these limits and at least min_band_width_um apart.
  double lower_limit_um = 3.0;
  double upper_limit_um = 25.0;
  double min_band_width_um = 0.2;
  int max_iterations = 100;
  double step_tolerance_um = 1e-7;   // converged when an accepted step moves both edges less than this
  double jacobian_step_um = 1e-4;    // central-difference step of the numerical Jacobian
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct EffectiveBandFit {
  radiometry::RadiometricParameters parameters;  // K, B, band_min_um, band_max_um (no response table)
  CalibrationEvaluation evaluation;
  int iterations = 0;
  bool converged = false;
  double rms_error_fit_k = 0;  // RMS of the fitted samples' residuals in kelvin
  std::string verdict;         // why not converged
};

// Needs at least 4 fit samples (4 unknowns) spanning a range: throws std::invalid_argument otherwise, or
// when DN does not rise with temperature.
EffectiveBandFit fit_effective_band(const std::vector<CalibrationSample>& samples, const BlackbodySource& source,
                                    const radiometry::RadiometricParameters& template_parameters,
                                    const EffectiveBandFitConfig& config = {});

}  // namespace thermolio::calib
