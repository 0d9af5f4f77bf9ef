#include "clients/view/PageMessage.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace thermolio::view {

PageMessage parse_page_message(std::string_view text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return RefusedMessage{"a page message must be a JSON object"};
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string()) return RefusedMessage{"a page message needs a string \"type\""};
  const std::string name = type->get<std::string>();
  if (name == "ping") {
    const auto t = j.find("t");
    return PingMessage{t != j.end() && t->is_number() ? t->get<double>() : 0.0};
  }
  if (name == "seek") {
    const auto p = j.find("position_ns");
    if (p == j.end() || !p->is_number()) return RefusedMessage{"seek needs a number \"position_ns\""};
    const double v = p->get<double>();
    if (!std::isfinite(v) || std::abs(v) > 9.2e18) return RefusedMessage{"seek: position_ns is out of range"};
    return SeekMessage{p->is_number_integer() ? p->get<std::int64_t>() : static_cast<std::int64_t>(v)};
  }
  if (name == "play") {
    const auto r = j.find("rate");
    const double rate = r != j.end() && r->is_number() ? r->get<double>() : 1.0;
    if (!(rate >= kMinPlayRate && rate <= kMaxPlayRate))
      return RefusedMessage{"play: rate must be between 0.1 and 20"};
    return PlayMessage{rate};
  }
  if (name == "pause") return PauseMessage{};
  return RefusedMessage{"unknown message type \"" + name.substr(0, 64) + "\" (ping, seek, play, pause)"};
}

}  // namespace thermolio::view
