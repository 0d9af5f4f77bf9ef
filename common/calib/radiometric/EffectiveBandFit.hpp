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
#include <optional>
#include <string>
#include <vector>

#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::calib {

struct EffectiveBandFitConfig {
  // Start of the search (the nominal band; template_parameters' band when absent).
  std::optional<double> initial_band_min_um =
      config::key(&initial_band_min_um, "initial_band_min_um", 8.0, config::Check<double>(config::positive),
                  "Lower edge of the band the search starts from, micrometres (null: the template's)");
  std::optional<double> initial_band_max_um =
      config::key(&initial_band_max_um, "initial_band_max_um", 14.0, config::Check<double>(config::positive),
                  "Upper edge of the band the search starts from, micrometres (null: the template's)");
  // The edges stay inside these limits and at least min_band_width_um apart.
  double lower_limit_um = config::key(&lower_limit_um, "lower_limit_um", 3.0, config::positive,
                                      "The fitted band's lower edge stays above this, micrometres");
  double upper_limit_um = config::key(&upper_limit_um, "upper_limit_um", 25.0, config::positive,
                                      "The fitted band's upper edge stays below this, micrometres; above "
                                      "lower_limit_um");
  double min_band_width_um = config::key(&min_band_width_um, "min_band_width_um", 0.2, config::positive,
                                         "The fitted band's edges stay at least this far apart, micrometres");
  int max_iterations = config::key(&max_iterations, "max_iterations", 100, config::at_least(1),
                                   "Levenberg-Marquardt iterations of the band fit at most");
  // converged when an accepted step moves both edges less than this
  double step_tolerance_um = config::key(&step_tolerance_um, "step_tolerance_um", 1e-7, config::positive,
                                         "The fit has converged when a step moves both edges less than this, "
                                         "micrometres");
  double jacobian_step_um =
      config::key(&jacobian_step_um, "jacobian_step_um", 1e-4, config::positive,
                  "Central-difference step of the numerical Jacobian, micrometres; below "
                  "min_band_width_um");
  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "radiometric.band_fit") const;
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
