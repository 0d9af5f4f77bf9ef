#pragma once
// thermolio/thermal_image (ThermalImage) as a foxglove::CompressedImage in the camera frame. The bytes are
// already a PNG or JPEG file and go over unchanged; only the format's name changes ("png", "jpeg").
// "png16" (the raw 16-bit DN) has no preview levels: a browser would show a nearly uniform grey, so it is
// not converted (std::nullopt), nor is an encoding we do not know.
#include <optional>
#include <string>

#include "clients/analyze/foxglove/FoxgloveMessages.hpp"
#include "idl/thermolio.h"

namespace thermolio::analyze::foxglove {

// Foxglove's format name for a ThermalImage encoding ("png" -> "png", "jpeg"/"jpg" -> "jpeg"), or nullopt.
std::optional<std::string> compressed_image_format(const std::string& encoding);

std::optional<CompressedImage> compressed_image_of(const thermolio_msg_ThermalImage& image,
                                                   const std::string& camera_frame);

}  // namespace thermolio::analyze::foxglove
