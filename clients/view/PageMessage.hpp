#pragma once
// What a page may send on its socket (PROTOCOL.md, "Page -> gateway"), parsed and checked. Everything else is
// refused with a reason the gateway sends back as an `error` message; nothing a page sends can stop the
// gateway.
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace thermolio::view {

struct PingMessage {
  double t = 0;  // the page's own clock, echoed back
};
struct SeekMessage {
  std::int64_t position_ns = 0;
};
struct PlayMessage {
  double rate = 1.0;  // 0.1 .. 20
};
struct PauseMessage {};
struct RefusedMessage {
  std::string reason;
};

using PageMessage = std::variant<PingMessage, SeekMessage, PlayMessage, PauseMessage, RefusedMessage>;

inline constexpr double kMinPlayRate = 0.1, kMaxPlayRate = 20.0;

PageMessage parse_page_message(std::string_view text);

}  // namespace thermolio::view
