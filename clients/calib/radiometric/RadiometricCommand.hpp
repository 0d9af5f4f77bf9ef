#pragma once
#include <string>
#include <vector>

#include "clients/calib/Subcommand.hpp"
#include "common/calib/radiometric/BlackbodyMeasurement.hpp"
#include "common/calib/radiometric/CalibrationPlot.hpp"
#include "common/calib/radiometric/EffectiveBandFit.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib_cli {

// The algorithm's settings `radiometric` runs with, the keys of --config / --set: radiometric.roi.* (locating
// the source), radiometric.settle.* (the drift test), radiometric.locate_frames and the nominal band of the
// K/B fit (radiometric.nominal_band_*), radiometric.band_fit.* (the effective-band model of --wide-range) and
// radiometric.plot.*. The blackbody's own properties (--source-emissivity, --ambient-c) and the set points
// are inputs, not keys: with --sim they also drive the simulated bench.
struct RadiometricSettings {
  calib::BlackbodyMeasurementConfig measurement = config::group(&measurement, "");
  calib::EffectiveBandFitConfig band_fit = config::group(&band_fit, "band_fit");
  calib::CalibrationPlotConfig plot = config::group(&plot, "plot");
  // Every Config's keys and rules; throws config::KeyRefused naming `where`.<key>.
  void validate(const std::string& where = "radiometric") const;
};

// The keys of *settings under "radiometric." (the object must outlive the schema).
config::ConfigSchema radiometric_schema(RadiometricSettings* settings);

// Registers the `radiometric` subcommand(s) on parent.
std::vector<Subcommand> add_radiometric_commands(CLI::App& parent);

}  // namespace thermolio::calib_cli
