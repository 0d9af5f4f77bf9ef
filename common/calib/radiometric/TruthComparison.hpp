#pragma once
// How far a fitted radiometric model reads from the truth over a temperature range: a camera following
// `truth` (DN of a blackbody at T, e.g. the simulator's ThermalImager::truth_model() or a FLIR-style Planck
// curve) is read back through the fitted parameters; the error curve is T_read - T. This is the
// noise-free model error, the part of the calibration's error that more frames cannot average away.
#include <functional>

#include "common/calib/radiometric/CalibrationPlot.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::calib {

struct TruthComparison {
  ErrorCurve curve;
  double max_abs_error_c = 0;
  double temperature_of_max_c = 0;
};

// truth_dn(T) = the camera's noise-free DN for a blackbody at T (emissivity 1). Samples from_c..to_c
// every step_c (both ends included). Throws std::invalid_argument for an empty range or a non-positive
// step, std::out_of_range when a DN reads outside the fitted model's table.
TruthComparison compare_with_truth(const radiometry::RadiometricParameters& fitted,
                                   const std::function<double(double)>& truth_dn, double from_c, double to_c,
                                   double step_c, const std::string& label);

}  // namespace thermolio::calib
