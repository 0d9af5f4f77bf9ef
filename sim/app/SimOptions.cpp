#include "sim/app/SimOptions.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "sim/rig/DefaultRig.hpp"
#include "sim/thermal/MicrobolometerResponse.hpp"
#include "sim/thermal/PixelRays.hpp"
#include "sim/thermal/ThermalImager.hpp"

namespace thermolio::sim {

const char* to_string(ImuMode mode) noexcept {
  switch (mode) {
    case ImuMode::kBuiltin:
      return "builtin";
    case ImuMode::kExternal:
      return "external";
    case ImuMode::kNone:
      return "none";
  }
  return "?";
}

ImuMode resolve_imu_mode(const SimOptions& o, bool model_has_imu) {
  if (o.imu == "auto") {
    if (model_has_imu) return ImuMode::kBuiltin;
    return o.live ? ImuMode::kNone : ImuMode::kExternal;
  }
  if (o.imu == "builtin") {
    if (!model_has_imu) throw std::invalid_argument("--imu builtin: the " + o.lidar_model + " has no built-in IMU");
    return ImuMode::kBuiltin;
  }
  if (o.imu == "external") return ImuMode::kExternal;  // live: over MAVLink, as a flight controller sends it
  if (o.imu == "none") return ImuMode::kNone;
  throw std::invalid_argument("--imu " + o.imu + ": not one of auto, builtin, external, none");
}

rig::RigCalibration simulated_rig(const SimOptions& o) {
  rig::RigCalibration rig = default_rig();
  rig.lidar.model = o.lidar_model;
  rig.camera.intrinsics = simulated_thermal_camera_intrinsics();
  const ThermalImagerConfig imager;
  // K and B of the simulated camera are defined against its TRUE spectral response (see ThermalImager.hpp),
  // which the rig states too: this rig is the camera's true calibration. The band is the nominal 8-14 um a
  // calibration would assume; a calibration procedure must not read the response from here.
  rig.camera.radiometry.gain_k = imager.gain_dn_per_w_m2_sr;
  rig.camera.radiometry.offset_b = imager.offset_dn;
  const radiometry::SpectralResponse response = microbolometer_response(imager.response);
  rig.camera.radiometry.response_wavelengths_um = response.wavelengths_um();
  rig.camera.radiometry.response_relative = response.relative_response();
  rig.camera.serial = o.camera_serial;
  rig.camera.ip = o.interface;
  return rig;
}

TruthClocks simulated_clocks(const SimOptions& o) {
  return {{o.lidar_clock_offset_s, o.lidar_clock_drift_ppm},
          {o.camera_clock_offset_s, o.camera_clock_drift_ppm}};
}

std::int64_t record_epoch_ns(const SimulatedWorld& world) {
  using namespace std::chrono;
  const SiteLocation& site = world.scene().description().location;
  const sys_days jan1 = year{site.year} / January / 1;
  const auto day = jan1 + days{site.day_of_year - 1};
  const double local_h = world.time_of_day_h(0.0);
  const double utc_s = (local_h - site.utc_offset_h) * 3600.0;
  return duration_cast<nanoseconds>(day.time_since_epoch()).count() + std::llround(utc_s * 1e9);
}

}  // namespace thermolio::sim
