#pragma once
// A calibrated temperature image (radiometry::TemperatureImage, degC) as an 8-bit grey preview and as the
// PNG or JPEG file thermolio/thermal_image carries (idl/thermolio.idl, ThermalImage): grey g stands for
// min_temperature_c + g / 255 * (max_temperature_c - min_temperature_c), linear, so a viewer reads a
// temperature back within half a grey step (JPEG adds its own error). Pure functions; OpenCV only in the
// .cpp (cv::imencode).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/preview/ThermalPreviewConfig.hpp"
#include "common/radiometry/TemperatureImage.hpp"

namespace thermolio::preview {

// The temperatures of grey 0 and 255.
struct GreyRange {
  float min_temperature_c = 0.0f;
  float max_temperature_c = 1.0f;
};

// The `percent` percentile (0 .. 100) of the finite values: linear between the sorted values around
// position percent / 100 * (n - 1). None when no value is finite.
std::optional<double> finite_percentile(std::span<const float> values, double percent);

// auto_percentile .. 100 - auto_percentile of the image's finite temperatures, widened about its middle to
// min_span_k; none when no pixel is finite.
std::optional<GreyRange> automatic_range(std::span<const float> temperature_c, double auto_percentile,
                                         double min_span_k);

// The image reduced by `factor` in each direction: each output pixel the mean of the finite temperatures
// of its factor x factor block (blocks at the right and bottom edges may be smaller); a block without a
// finite one keeps its first pixel (an infinity tells hot from cold). Throws std::invalid_argument for a
// factor below 1 or an image whose size does not match its pixels.
radiometry::TemperatureImage downscaled(const radiometry::TemperatureImage& image, int factor);

struct GreyPreview {
  int width_px = 0, height_px = 0;
  GreyRange range;
  std::vector<uint8_t> grey;  // row-major; below the range 0, above it 255 (-inf 0, +inf 255, NaN 0)
};

// The image downscaled (config.downscale) and mapped onto 0 .. 255 over config.range's range (auto: of
// the downscaled image; a frame without a finite pixel: the fixed range). The range is the one written in
// the message (float), exactly. Throws std::invalid_argument for a config validate() refuses.
GreyPreview grey_preview(const radiometry::TemperatureImage& image, const ThermalPreviewConfig& config);

struct EncodedPreview {
  std::string encoding;  // "png" or "jpeg", as ThermalImage.encoding
  int width_px = 0, height_px = 0;
  GreyRange range;
  std::vector<uint8_t> bytes;  // the file
};

// grey_preview, then the PNG (8-bit grey) or JPEG (config.jpeg_quality) file. Throws std::runtime_error
// when the encoder fails.
EncodedPreview encode_preview(const radiometry::TemperatureImage& image, const ThermalPreviewConfig& config);

}  // namespace thermolio::preview
