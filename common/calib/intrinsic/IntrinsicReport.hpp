#pragma once
// The intrinsic calibration's result as JSON (what `thermolio-calib intrinsic --json` prints and a rig-side
// solver would return): the model, the RMS, every view's error and whether it was rejected and why.
#include <nlohmann/json.hpp>

#include "common/calib/intrinsic/IntrinsicCalibrator.hpp"
#include "common/calib/intrinsic/ModelDifference.hpp"

namespace thermolio::calib {

// {accepted, verdict, fx_px, fy_px, cx_px, cy_px, distortion: [k1 k2 p1 p2 k3], width_px, height_px, rms_px,
//  used_views, rejected_views, rejected_view_names, views: [{name, rms_px, rejected, reason?}],
//  standard_deviations: {...}}
nlohmann::json intrinsic_result_json(const IntrinsicCalibrationResult& result);

// Against a truth model: {fx_error_percent, fy_error_percent, cx_error_px, cy_error_px,
//  model_difference_max_px, model_difference_rms_px, model_difference_worst_pixel, ...}
nlohmann::json truth_comparison_json(const camera::CameraIntrinsics& truth,
                                     const camera::CameraIntrinsics& estimate,
                                     const ModelDifference& difference);

}  // namespace thermolio::calib
