#pragma once
// Least-squares fit of the radiometric calibration DN = K * L(T) + B (paper §3.2) from blackbody set points:
// pairs of a reference temperature and the mean DN the camera read looking at the source. L is the band
// radiance over the given response. Ordinary least squares in DN (the camera's noise is in DN and about the
// same at every set point). Reports each point's residual in DN and in kelvin (through the fitted model's
// slope), so a calibration report can say how well the line holds.
#include <string>
#include <vector>

#include "common/radiometry/SpectralResponse.hpp"

namespace thermolio::radiometry {

struct CalibrationPoint {
  double temperature_c = 0;  // reference (blackbody) temperature
  double dn = 0;             // mean DN over the source's region of interest
};

struct GainOffsetFit {
  double gain_k = 0;    // DN per W/(m^2 sr)
  double offset_b = 0;  // DN
  std::vector<double> radiance_w_m2_sr;  // L(T) of each point, as used by the fit
  std::vector<double> residual_dn;       // measured - fitted
  std::vector<double> residual_k;        // the fitted model's temperature of the measured DN - reference
  double rms_residual_dn = 0;
  double max_abs_residual_k = 0;
};

// Throws std::invalid_argument naming the point when there are fewer than 2 points, a value is not finite,
// all temperatures are equal (the line is undetermined), or the fitted gain is not positive (DN falls as the
// source warms: wrong polarity or a bad capture).
GainOffsetFit fit_gain_offset(const std::vector<CalibrationPoint>& points, const SpectralResponse& response);

}  // namespace thermolio::radiometry
