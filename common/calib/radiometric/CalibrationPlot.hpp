#pragma once
// The radiometric calibration's figure (paper Fig. 2b and issue 6): left, DN against the radiance the camera
// saw with the fitted line DN = K L + B; right, the error curve dT = T_measured - T_reference against T,
// fitted and validation set points marked apart, with optional dense curves (e.g. the model against the
// simulator's truth) and other samples read through the same model (e.g. set points outside the fitted
// range). Drawn with OpenCV into a PNG.
#include <string>
#include <vector>

#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/config/Key.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::calib {

struct ErrorCurve {
  std::string label;
  std::vector<double> temperature_c;
  std::vector<double> error_c;
};

struct CalibrationPlotConfig {
  int width_px =
      config::key(&width_px, "width_px", 1400, {400, 8000}, "Width of the calibration plot, pixels");
  int height_px =
      config::key(&height_px, "height_px", 620, {300, 8000}, "Height of the calibration plot, pixels");
  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "radiometric.plot") const;
};

struct CalibrationPlotInput {
  std::string title;
  radiometry::RadiometricParameters parameters;  // the fitted model (its line in the left panel)
  CalibrationEvaluation evaluation;              // fitted (filled) and validation (hollow) set points
  std::vector<SampleResult> other_samples;       // drawn grey (e.g. outside the fitted range)
  std::string other_label = "other set points";
  std::vector<ErrorCurve> curves;                // drawn as lines in the error panel
};

// Throws std::invalid_argument for a bad config or an input without samples, std::runtime_error naming
// the path when the PNG cannot be written.
void write_calibration_plot(const std::string& png_path, const CalibrationPlotInput& input,
                            const CalibrationPlotConfig& config = {});

}  // namespace thermolio::calib
