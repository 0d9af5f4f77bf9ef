#include "clients/analyze/foxglove/ImageConversion.hpp"

#include "common/dds/Message.hpp"

namespace thermolio::analyze::foxglove {

std::optional<std::string> compressed_image_format(const std::string& encoding) {
  if (encoding == "png") return "png";
  if (encoding == "jpeg" || encoding == "jpg") return "jpeg";
  return std::nullopt;
}

std::optional<CompressedImage> compressed_image_of(const thermolio_msg_ThermalImage& image,
                                                   const std::string& camera_frame) {
  auto format = compressed_image_format(std::string(dds::view(image.encoding)));
  if (!format) return std::nullopt;
  const auto bytes = dds::elements(image.data);
  return CompressedImage{image.stamp_ns, camera_frame, std::vector<uint8_t>(bytes.begin(), bytes.end()),
                         std::move(*format)};
}

}  // namespace thermolio::analyze::foxglove
