#include "clients/calib/radiometric/RadiometricReport.hpp"

namespace thermolio::calib_cli {

nlohmann::json to_json(const calib::SetPointMeasurement& m) {
  nlohmann::json j{{"reference_temperature_c", m.reference_temperature_c},
                   {"validation", m.validation},
                   {"settled", m.settled},
                   {"frames", m.frames},
                   {"settled_frames", m.settled_frames},
                   {"rejected_frames", m.frames - m.settled_frames}};
  if (m.settled) {
    j["mean_dn"] = m.mean_dn;
    j["standard_error_dn"] = m.standard_error_dn;
    j["first_settled_time_s"] = m.first_settled_time_s;
    j["settled_after_s"] = m.settled_after_s;
    j["max_settled_drift_mk_per_s"] = m.max_settled_drift_mk_per_s;
    j["spatial_std_dn"] = m.spatial_std_dn;
    j["spatial_noise_mk"] = 1e3 * m.spatial_std_dn / m.dn_per_kelvin;
    j["dn_per_kelvin"] = m.dn_per_kelvin;
  } else {
    j["verdict"] = m.verdict;
  }
  return j;
}

nlohmann::json to_json(const calib::SourceRoi& roi) {
  const cv::Rect& b = roi.source_bounds_px;
  return {{"located", roi.located},
          {"source_bounds_px", {b.x, b.y, b.width, b.height}},
          {"source_pixels", roi.source_pixels},
          {"roi_pixels", roi.roi_pixels},
          {"roi_fraction_of_source", roi.roi_fraction_of_source},
          {"contrast_dn", roi.contrast_dn}};
}

nlohmann::json to_json(const calib::BlackbodyMeasurementResult& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& m : r.set_points) points.push_back(to_json(m));
  nlohmann::json j{{"roi", to_json(r.roi)}, {"all_settled", r.all_settled}, {"set_points", points}};
  if (!r.all_settled) j["verdict"] = r.verdict;
  return j;
}

nlohmann::json to_json(const calib::CalibrationEvaluation& e) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& s : e.samples) {
    points.push_back({{"temperature_c", s.temperature_c},
                      {"validation", s.validation},
                      {"dn", s.dn},
                      {"radiance_w_m2_sr", s.radiance_w_m2_sr},
                      {"fitted_dn", s.fitted_dn},
                      {"residual_dn", s.residual_dn},
                      {"measured_temperature_c", s.measured_temperature_c},
                      {"error_c", s.error_c}});
  }
  return {{"max_abs_error_c", e.max_abs_error_validation_c},
          {"max_abs_error_fit_c", e.max_abs_error_fit_c},
          {"max_abs_error_all_c", e.max_abs_error_c},
          {"rms_residual_dn", e.rms_residual_dn},
          {"fit_points", e.fit_count},
          {"validation_points", e.validation_count},
          {"points", points}};
}

nlohmann::json parameters_json(const radiometry::RadiometricParameters& p) {
  return {{"gain_k", p.gain_k}, {"offset_b", p.offset_b}, {"band_min_um", p.band_min_um}, {"band_max_um", p.band_max_um}};
}

nlohmann::json to_json(const calib::TruthComparison& c, int every) {
  nlohmann::json curve = nlohmann::json::array();
  for (std::size_t i = 0; i < c.curve.temperature_c.size(); i += static_cast<std::size_t>(every))
    curve.push_back({c.curve.temperature_c[i], c.curve.error_c[i]});
  return {{"max_abs_error_c", c.max_abs_error_c},
          {"temperature_of_max_c", c.temperature_of_max_c},
          {"range_c", {c.curve.temperature_c.front(), c.curve.temperature_c.back()}},
          {"curve_temperature_error_c", curve}};
}

}  // namespace thermolio::calib_cli
