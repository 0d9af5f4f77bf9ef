#pragma once
// One WebSocket message as the gateway sends it (PROTOCOL.md): a text frame holding a JSON object, or a
// binary frame "u32 LE header length, JSON header, payload". Built once per DDS sample and shared, immutable,
// by every page's queue, so a tile sent to ten pages is one allocation.
#include <cstdint>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>

namespace thermolio::view {

struct Frame {
  bool binary = false;
  std::string bytes;
};
using FramePtr = std::shared_ptr<const Frame>;

FramePtr text_frame(const nlohmann::json& message);
FramePtr binary_frame(const nlohmann::json& header, std::span<const std::uint8_t> payload);

// Host clock (CLOCK_REALTIME) in ns since the UNIX epoch: the `gateway_ns` of forwarded messages.
std::int64_t realtime_ns();

}  // namespace thermolio::view
