#include "common/calib/intrinsic/IntrinsicReport.hpp"

namespace thermolio::calib {

nlohmann::json intrinsic_result_json(const IntrinsicCalibrationResult& r) {
  const camera::CameraIntrinsics& c = r.intrinsics;
  nlohmann::json views = nlohmann::json::array();
  nlohmann::json rejected = nlohmann::json::array();
  for (const ViewResult& v : r.views) {
    nlohmann::json view{{"name", v.name}, {"rms_px", v.rms_px}, {"rejected", v.rejected}};
    if (v.rejected) {
      view["reason"] = v.rejection_reason;
      rejected.push_back(v.name);
    }
    views.push_back(std::move(view));
  }
  const auto& s = r.standard_deviations;
  return {
      {"accepted", r.accepted},
      {"verdict", r.verdict},
      {"width_px", c.width_px},
      {"height_px", c.height_px},
      {"fx_px", c.fx_px},
      {"fy_px", c.fy_px},
      {"cx_px", c.cx_px},
      {"cy_px", c.cy_px},
      {"distortion", {c.k1, c.k2, c.p1, c.p2, c.k3}},
      {"distortion_order", {"k1", "k2", "p1", "p2", "k3"}},
      {"rms_px", r.rms_px},
      {"used_views", r.used_views},
      {"rejected_views", r.rejected_views},
      {"rejected_view_names", rejected},
      {"views", views},
      {"standard_deviations",
       {{"fx_px", s[0]},
        {"fy_px", s[1]},
        {"cx_px", s[2]},
        {"cy_px", s[3]},
        {"k1", s[4]},
        {"k2", s[5]},
        {"p1", s[6]},
        {"p2", s[7]},
        {"k3", s[8]}}},
  };
}

nlohmann::json truth_comparison_json(const camera::CameraIntrinsics& truth,
                                     const camera::CameraIntrinsics& estimate, const ModelDifference& d) {
  return {
      {"fx_error_percent", 100.0 * (estimate.fx_px - truth.fx_px) / truth.fx_px},
      {"fy_error_percent", 100.0 * (estimate.fy_px - truth.fy_px) / truth.fy_px},
      {"cx_error_px", estimate.cx_px - truth.cx_px},
      {"cy_error_px", estimate.cy_px - truth.cy_px},
      {"truth",
       {{"fx_px", truth.fx_px},
        {"fy_px", truth.fy_px},
        {"cx_px", truth.cx_px},
        {"cy_px", truth.cy_px},
        {"distortion", {truth.k1, truth.k2, truth.p1, truth.p2, truth.k3}}}},
      {"model_difference_max_px", d.max_px},
      {"model_difference_rms_px", d.rms_px},
      {"model_difference_mean_px", d.mean_px},
      {"model_difference_worst_pixel", {d.worst_pixel.x(), d.worst_pixel.y()}},
      {"model_difference_samples", d.samples},
      {"model_difference_failed", d.failed},
  };
}

}  // namespace thermolio::calib
