#include "common/preview/ThermalPreview.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "common/util/Percentile.hpp"

namespace thermolio::preview {

std::optional<double> finite_percentile(std::span<const float> values, double percent) {
  std::vector<float> finite;
  finite.reserve(values.size());
  for (float v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (finite.empty()) return std::nullopt;
  return util::percentile(finite, std::clamp(percent, 0.0, 100.0), util::PercentileMethod::kLinear);
}

std::optional<GreyRange> automatic_range(std::span<const float> temperature_c, double auto_percentile,
                                         double min_span_k) {
  const std::optional<double> low = finite_percentile(temperature_c, auto_percentile);
  if (!low) return std::nullopt;
  double lo = *low, hi = *finite_percentile(temperature_c, 100.0 - auto_percentile);
  if (hi - lo < min_span_k) {
    const double middle = 0.5 * (lo + hi);
    lo = middle - 0.5 * min_span_k;
    hi = middle + 0.5 * min_span_k;
  }
  return GreyRange{static_cast<float>(lo), static_cast<float>(hi)};
}

radiometry::TemperatureImage downscaled(const radiometry::TemperatureImage& image, int factor) {
  const int w = image.width_px, h = image.height_px;
  if (factor < 1) throw std::invalid_argument("preview: downscale factor " + std::to_string(factor) + " < 1");
  if (w < 0 || h < 0 ||
      image.temperature_c.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw std::invalid_argument("preview: " + std::to_string(image.temperature_c.size()) +
                                " temperatures for " + std::to_string(w) + " x " + std::to_string(h) + " px");
  }
  if (factor == 1) return image;
  radiometry::TemperatureImage out;
  out.width_px = (w + factor - 1) / factor;
  out.height_px = (h + factor - 1) / factor;
  out.temperature_c.resize(static_cast<std::size_t>(out.width_px) * static_cast<std::size_t>(out.height_px));
  for (int by = 0; by < out.height_px; ++by) {
    for (int bx = 0; bx < out.width_px; ++bx) {
      double sum = 0.0;
      int count = 0;
      for (int y = by * factor; y < std::min(h, (by + 1) * factor); ++y) {
        const float* row =
            image.temperature_c.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
        for (int x = bx * factor; x < std::min(w, (bx + 1) * factor); ++x) {
          if (std::isfinite(row[x])) {
            sum += row[x];
            ++count;
          }
        }
      }
      const float first =
          image.temperature_c[static_cast<std::size_t>(by) * factor * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(bx) * factor];
      out.temperature_c[static_cast<std::size_t>(by) * static_cast<std::size_t>(out.width_px) + bx] =
          count > 0 ? static_cast<float>(sum / count) : first;
    }
  }
  return out;
}

GreyPreview grey_preview(const radiometry::TemperatureImage& image, const ThermalPreviewConfig& config) {
  try {
    config.validate();
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("preview: ") + e.what());
  }
  radiometry::TemperatureImage small = downscaled(image, config.downscale);
  GreyPreview out;
  out.width_px = small.width_px;
  out.height_px = small.height_px;
  const GreyRange fixed{static_cast<float>(config.min_temperature_c),
                        static_cast<float>(config.max_temperature_c)};
  out.range =
      config.range == PreviewRange::kFixed
          ? fixed
          : automatic_range(small.temperature_c, config.auto_percentile, config.min_span_k).value_or(fixed);
  // The floats the message carries are the range used: a reader's inverse matches exactly.
  const double lo = out.range.min_temperature_c;
  const double scale = 255.0 / (static_cast<double>(out.range.max_temperature_c) - lo);
  out.grey.resize(small.temperature_c.size());
  std::transform(small.temperature_c.begin(), small.temperature_c.end(), out.grey.begin(), [&](float t) {
    const double level = std::round((t - lo) * scale);
    // NaN compares false both ways: grey 0.
    return static_cast<uint8_t>(level >= 255.0 ? 255.0 : level > 0.0 ? level : 0.0);
  });
  return out;
}

EncodedPreview encode_preview(const radiometry::TemperatureImage& image, const ThermalPreviewConfig& config) {
  GreyPreview grey = grey_preview(image, config);
  EncodedPreview out;
  out.width_px = grey.width_px;
  out.height_px = grey.height_px;
  out.range = grey.range;
  if (grey.grey.empty()) throw std::runtime_error("preview: an empty image cannot be encoded");
  const cv::Mat mat(grey.height_px, grey.width_px, CV_8UC1, grey.grey.data());
  bool ok = false;
  if (config.encoding == PreviewEncoding::kJpeg) {
    out.encoding = "jpeg";
    ok = cv::imencode(".jpg", mat, out.bytes, {cv::IMWRITE_JPEG_QUALITY, config.jpeg_quality});
  } else {
    out.encoding = "png";
    ok = cv::imencode(".png", mat, out.bytes);
  }
  if (!ok) {
    throw std::runtime_error("preview: OpenCV could not encode the " + std::to_string(grey.width_px) + " x " +
                             std::to_string(grey.height_px) + " px preview as " + out.encoding);
  }
  return out;
}

}  // namespace thermolio::preview
