#pragma once
// Percent-decoding of URL parts (RFC 3986): one escape pass, refusing bad escapes and control bytes (NUL
// included) so nothing downstream sees them.
#include <optional>
#include <string>
#include <string_view>

namespace thermolio::view {

// `plus_is_space`: for query values (form encoding); never for paths.
std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space = false);

// The path of a request target, and one decoded query parameter of it (nullopt when absent or malformed).
std::string_view target_path(std::string_view target);
std::optional<std::string> query_parameter(std::string_view target, std::string_view name);

}  // namespace thermolio::view
