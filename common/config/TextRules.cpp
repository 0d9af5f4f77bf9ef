#include "common/config/TextRules.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>

namespace thermolio::config {

bool is_valid_device_id(const std::string& id) {
  return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

bool is_empty_or_device_id(const std::string& id) { return id.empty() || is_valid_device_id(id); }

bool is_ipv4_address(const std::string& text) {
  in_addr address{};
  return text.find('\0') == std::string::npos && inet_pton(AF_INET, text.c_str(), &address) == 1;
}

bool is_empty_or_ipv4_address(const std::string& text) { return text.empty() || is_ipv4_address(text); }

bool is_visible_ascii(const std::string& text, std::size_t max_size) {
  return !text.empty() && text.size() <= max_size &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return c > 0x20 && c < 0x7f; });
}

}  // namespace thermolio::config
