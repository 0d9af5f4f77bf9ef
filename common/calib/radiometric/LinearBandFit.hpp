#pragma once
// The paper's radiometric model fitted to blackbody set points (§3.2a): DN = K L(T) + B with L the band
// radiance over a rectangular band (8-14 um), validated on set points left out of the fit.
//
// A real extended source is not a perfect blackbody: with emissivity eps it also reflects the room
// (ambient_temperature_c), so the camera sees L_src = eps L(T) + (1 - eps) L(T_amb). That is still linear in
// L(T): the ordinary K/B fit (radiometry::fit_gain_offset) of DN against L(T) gives K' = eps K and
// B' = B + (1 - eps) K L(T_amb), from which K and B of the camera follow exactly. Reading a set point back
// uses the same correction (RadiometricModel::object_temperature_from_dn).
#include <string>
#include <vector>

#include "common/config/Key.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::calib {

// The calibration source and the room it stands in.
struct BlackbodySource {
  double emissivity =
      config::key(&emissivity, "emissivity", 0.98, {config::positive, 1.0},
                  "Emissivity of the blackbody source's surface in the camera's band, (0, 1]");
  // what it reflects (the paper's lab: 22 +- 1 C)
  double ambient_temperature_c =
      config::key(&ambient_temperature_c, "ambient_temperature_c", 22.0,
                  {"above -273.15", [](const double& t) { return t > -273.15; }},
                  "Temperature of the surroundings the source reflects, degC (the paper's lab: 22 +- 1)");
  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "radiometric.source") const;
};

struct CalibrationSample {
  double temperature_c = 0;  // reference temperature of the source
  double dn = 0;             // mean DN of its settled frames' ROI
  bool validation = false;   // left out of the fit
};

struct SampleResult {
  double temperature_c = 0;
  bool validation = false;
  double dn = 0;
  double radiance_w_m2_sr = 0;  // L_src the camera saw under the model's band (eps L(T) + (1 - eps) L(T_amb))
  double fitted_dn = 0;         // K L_src + B
  double residual_dn = 0;       // dn - fitted_dn
  double measured_temperature_c = 0;  // what the calibrated model reads from dn
  double error_c = 0;                 // measured_temperature_c - temperature_c
};

struct CalibrationEvaluation {
  std::vector<SampleResult> samples;
  double max_abs_error_fit_c = 0;         // over the fitted samples
  double max_abs_error_validation_c = 0;  // over the left-out samples (0 when there are none)
  double max_abs_error_c = 0;             // over all
  double rms_residual_dn = 0;             // over all
  std::size_t fit_count = 0, validation_count = 0;
};

// Reads every sample back through `parameters` (its band or response). Throws std::invalid_argument for
// invalid parameters or source, std::out_of_range when a DN reads outside the model's table.
CalibrationEvaluation evaluate_calibration(const radiometry::RadiometricParameters& parameters,
                                           const std::vector<CalibrationSample>& samples,
                                           const BlackbodySource& source);

struct LinearBandFit {
  radiometry::RadiometricParameters parameters;  // K, B and the band; the rest from the template
  CalibrationEvaluation evaluation;
};

// Fits K and B on the samples not marked validation, over the rectangular band of `template_parameters`
// (band_min_um..band_max_um; a response it carries is dropped: the result is the band model), keeping its
// default emissivity. Throws std::invalid_argument (from fit_gain_offset, naming the point) for fewer than
// 2 fit samples, equal temperatures or DN that does not rise with temperature.
LinearBandFit fit_linear_band(const std::vector<CalibrationSample>& samples, const BlackbodySource& source,
                              const radiometry::RadiometricParameters& template_parameters);

}  // namespace thermolio::calib
