#pragma once
// How the thermal preview publisher paces and draws thermolio/thermal_image (daemon/preview/
// ThermalPreviewPublisher.hpp): preview.rate_hz declared here, the image's keys (preview.encoding,
// preview.range, ...) in common/preview/ThermalPreviewConfig.hpp as a group beside it, and the wiring the
// daemon sets in code.
#include <cstddef>

#include "common/config/Key.hpp"
#include "common/preview/ThermalPreviewConfig.hpp"
#include "common/radiometry/TemperatureImage.hpp"

namespace thermolio::daemon {

struct ThermalPreviewPublisherConfig {
  // A few Hz is what a tablet shows beside the 3D view; a 640 x 512 PNG is ~0.2-0.3 MB, so 4 Hz stays near
  // 1 MB/s. The camera's own rate is the upper bound whatever is set.
  double rate_hz = config::key(&rate_hz, "rate_hz", 4.0, config::Check<double>{0.1, 60.0}.or_exactly(0.0),
                               "Previews per second (wall clock) on thermolio/thermal_image, of the frames "
                               "the camera delivers (at most its frame rate), Hz; 0: none published");
  // preview.encoding, preview.jpeg_quality, preview.range, preview.auto_percentile, preview.min_span_k,
  // preview.min_temperature_c, preview.max_temperature_c, preview.downscale.
  preview::ThermalPreviewConfig image = config::group(&image, "");
  // Not keys. The fusion's surface correction (fusion.emissivity, fusion.reflected_temperature_c), so the
  // preview's temperatures are those painted on thermolio/cloud.
  radiometry::SurfaceCorrection correction;
  std::size_t queue_frames = 2;  // frames waiting for conversion; a preview older than that is stale

  // The keys' checks and the image's rules; throws config::KeyRefused naming `where`.<key>.
  void validate(const std::string& where = "preview") const {
    config::validate_keys(*this, where);
    image.validate(where);
  }
};

}  // namespace thermolio::daemon
