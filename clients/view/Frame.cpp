#include "clients/view/Frame.hpp"

#include <chrono>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace thermolio::view {

FramePtr text_frame(const nlohmann::json& message) {
  auto frame = std::make_shared<Frame>();
  frame->bytes = message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return frame;
}

FramePtr binary_frame(const nlohmann::json& header, std::span<const std::uint8_t> payload) {
  const std::string text = header.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("frame header too long");
  const auto length = static_cast<std::uint32_t>(text.size());
  auto frame = std::make_shared<Frame>();
  frame->binary = true;
  frame->bytes.resize(4 + text.size() + payload.size());
  char* out = frame->bytes.data();
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((length >> (8 * i)) & 0xffu);
  std::memcpy(out + 4, text.data(), text.size());
  if (!payload.empty()) std::memcpy(out + 4 + text.size(), payload.data(), payload.size());
  return frame;
}

std::int64_t realtime_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace thermolio::view
