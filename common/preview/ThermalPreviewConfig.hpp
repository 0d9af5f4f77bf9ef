#pragma once
// How a temperature image becomes an 8-bit preview (common/preview/ThermalPreview.hpp): its grey scale's
// range, size and encoding. The keys (the daemon's preview.*) are declared here (common/config/Key.hpp).
#include <string>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::preview {

enum class PreviewEncoding { kPng, kJpeg };
enum class PreviewRange { kAuto, kFixed };

struct ThermalPreviewConfig {
  PreviewEncoding encoding =
      config::key(&encoding, "encoding", PreviewEncoding::kPng,
                  {{PreviewEncoding::kPng, "png"}, {PreviewEncoding::kJpeg, "jpeg"}},
                  "Encoding of the preview: png (8-bit grey, lossless) or jpeg (smaller, "
                  "preview.jpeg_quality)");
  int jpeg_quality = config::key(&jpeg_quality, "jpeg_quality", 85, {1, 100},
                                 "JPEG quality of the preview, 1 .. 100 (with preview.encoding jpeg)");
  PreviewRange range = config::key(
      &range, "range", PreviewRange::kAuto, {{PreviewRange::kAuto, "auto"}, {PreviewRange::kFixed, "fixed"}},
      "Temperatures mapped to grey 0 and 255: auto (each frame's preview.auto_percentile .. 100 - "
      "auto_percentile of its pixels, at least preview.min_span_k wide) or fixed "
      "(preview.min_temperature_c .. max_temperature_c)");
  // The robust range ignores a few hot or dead pixels and a sliver of sky; 1 % of a 640 x 512 frame is
  // 3300 pixels.
  double auto_percentile =
      config::key(&auto_percentile, "auto_percentile", 1.0, config::interval(0.0, true, 50.0, false),
                  "With preview.range auto: grey 0 is this percentile of the frame's temperatures, 255 the "
                  "(100 - this) percentile, percent");
  // A uniform scene (a blackbody, a wall in the shade) would otherwise stretch its noise over the grey scale.
  double min_span_k =
      config::key(&min_span_k, "min_span_k", 1.0, {0.01, 1000.0},
                  "With preview.range auto: a frame's range is widened about its middle to at "
                  "least this span, kelvin");
  double min_temperature_c =
      config::key(&min_temperature_c, "min_temperature_c", -20.0, {-273.0, 2000.0},
                  "With preview.range fixed (and for a frame without a convertible pixel): the temperature "
                  "of grey 0, degC");
  double max_temperature_c = config::key(&max_temperature_c, "max_temperature_c", 60.0, {-273.0, 2000.0},
                                         "The temperature of grey 255 with preview.range fixed, degC; above "
                                         "preview.min_temperature_c");
  int downscale = config::key(&downscale, "downscale", 1, {1, 8},
                              "The preview is the frame reduced by this factor in each direction (the mean "
                              "temperature of each block of n x n pixels); 1: full size");

  // The keys' checks and max_temperature_c > min_temperature_c; throws config::KeyRefused naming
  // `where`.<key>.
  void validate(const std::string& where = "preview") const {
    config::validate_keys(*this, where);
    if (!(max_temperature_c > min_temperature_c)) {
      config::refuse(
          where, "max_temperature_c", max_temperature_c,
          "must be above " + where + ".min_temperature_c (" + config::format_plain(min_temperature_c) + ")");
    }
  }
};

}  // namespace thermolio::preview
