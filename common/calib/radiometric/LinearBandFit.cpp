#include "common/calib/radiometric/LinearBandFit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/GainOffsetFit.hpp"
#include "common/radiometry/Planck.hpp"
#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::calib {

void BlackbodySource::validate(const std::string& where) const { config::validate_keys(*this, where); }

CalibrationEvaluation evaluate_calibration(const radiometry::RadiometricParameters& parameters,
                                           const std::vector<CalibrationSample>& samples,
                                           const BlackbodySource& source) {
  source.validate();
  const radiometry::RadiometricModel model(parameters);
  const auto& table = model.table();
  const double ambient_radiance = table.radiance_w_m2_sr(source.ambient_temperature_c);
  CalibrationEvaluation e;
  double sum_sq = 0;
  for (const CalibrationSample& s : samples) {
    SampleResult r;
    r.temperature_c = s.temperature_c;
    r.validation = s.validation;
    r.dn = s.dn;
    r.radiance_w_m2_sr =
        source.emissivity * table.radiance_w_m2_sr(s.temperature_c) + (1.0 - source.emissivity) * ambient_radiance;
    r.fitted_dn = model.dn_from_radiance(r.radiance_w_m2_sr);
    r.residual_dn = s.dn - r.fitted_dn;
    r.measured_temperature_c = model.object_temperature_from_dn(s.dn, source.emissivity, source.ambient_temperature_c);
    r.error_c = r.measured_temperature_c - s.temperature_c;
    sum_sq += r.residual_dn * r.residual_dn;
    const double a = std::abs(r.error_c);
    if (s.validation) {
      ++e.validation_count;
      e.max_abs_error_validation_c = std::max(e.max_abs_error_validation_c, a);
    } else {
      ++e.fit_count;
      e.max_abs_error_fit_c = std::max(e.max_abs_error_fit_c, a);
    }
    e.max_abs_error_c = std::max(e.max_abs_error_c, a);
    e.samples.push_back(r);
  }
  e.rms_residual_dn = samples.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(samples.size()));
  return e;
}

LinearBandFit fit_linear_band(const std::vector<CalibrationSample>& samples, const BlackbodySource& source,
                              const radiometry::RadiometricParameters& template_parameters) {
  source.validate();
  std::vector<radiometry::CalibrationPoint> points;
  for (const CalibrationSample& s : samples)
    if (!s.validation) points.push_back({s.temperature_c, s.dn});
  const auto band =
      radiometry::SpectralResponse::rectangular(template_parameters.band_min_um, template_parameters.band_max_um);
  // DN = K' L(T) + B' with K' = eps K, B' = B + (1 - eps) K L(T_amb).
  const radiometry::GainOffsetFit line = radiometry::fit_gain_offset(points, band);
  LinearBandFit fit;
  fit.parameters = template_parameters;
  fit.parameters.response_wavelengths_um.clear();
  fit.parameters.response_relative.clear();
  fit.parameters.gain_k = line.gain_k / source.emissivity;
  const double ambient_radiance =
      radiometry::band_radiance_w_m2_sr(band, radiometry::kelvin_from_celsius(source.ambient_temperature_c));
  fit.parameters.offset_b = line.offset_b - (1.0 - source.emissivity) * fit.parameters.gain_k * ambient_radiance;
  fit.evaluation = evaluate_calibration(fit.parameters, samples, source);
  return fit;
}

}  // namespace thermolio::calib
