#pragma once
// Rules for the text of configuration values that several components share (a device id, an IPv4 address,
// an identification string), as predicates for config::Check rules and with the text that describes them.
#include <string>

namespace thermolio::config {

// A device id is what other programs type after --device: 1..64 of [A-Za-z0-9_.-].
bool is_valid_device_id(const std::string& id);
inline constexpr const char* kDeviceIdRule = "1..64 of A-Z a-z 0-9 _ . -";
bool is_empty_or_device_id(const std::string& id);

// Dotted-quad IPv4 text ("192.168.1.50"), as inet_pton accepts it.
bool is_ipv4_address(const std::string& text);
inline constexpr const char* kIpv4Rule = "an IPv4 address (a.b.c.d)";
bool is_empty_or_ipv4_address(const std::string& text);

// Printable ASCII without spaces, 1..max_size characters (GigE Vision identification strings).
bool is_visible_ascii(const std::string& text, std::size_t max_size);

}  // namespace thermolio::config
