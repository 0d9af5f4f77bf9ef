#pragma once
// The radiometric calibration's results as JSON (thermolio-calib radiometric --json).
#include <nlohmann/json.hpp>

#include "common/calib/radiometric/BlackbodyMeasurement.hpp"
#include "common/calib/radiometric/EffectiveBandFit.hpp"
#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/calib/radiometric/TruthComparison.hpp"

namespace thermolio::calib_cli {

nlohmann::json to_json(const calib::SetPointMeasurement& m);
nlohmann::json to_json(const calib::SourceRoi& roi);
nlohmann::json to_json(const calib::BlackbodyMeasurementResult& r);
// samples with per-point residuals, and the max errors
nlohmann::json to_json(const calib::CalibrationEvaluation& e);
// gain_k, offset_b, band_min_um, band_max_um
nlohmann::json parameters_json(const radiometry::RadiometricParameters& p);
// max |error|, where, and the curve every `every` samples
nlohmann::json to_json(const calib::TruthComparison& c, int every = 1);

}  // namespace thermolio::calib_cli
