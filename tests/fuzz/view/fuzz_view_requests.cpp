// libFuzzer target: hostile requests to thermolio-view's gateway (see CMakeLists.txt for the byte layout).
// Refusals are fine; a crash, a sanitizer report, a hang or an exception escaping a parser is not. Checked
// beyond "does not crash": a path that passes safe_relative_path holds no ".." segment, backslash or control
// byte and is relative; a command that passes names only a verb the viewer offers.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "clients/view/CommandRequest.hpp"
#include "clients/view/PageMessage.hpp"
#include "clients/view/StaticFiles.hpp"
#include "clients/view/UrlText.hpp"

namespace {

void check_path(std::string_view text) {
  const auto path = thermolio::view::safe_relative_path(thermolio::view::target_path(text));
  if (path) {
    if (path->empty() || path->front() == '/' || path->find('\\') != std::string::npos) __builtin_trap();
    if (*path == ".." || path->starts_with("../") || path->find("/../") != std::string::npos ||
        path->ends_with("/.."))
      __builtin_trap();
    for (const char c : *path)
      if (static_cast<unsigned char>(c) < 0x20) __builtin_trap();
  }
  (void)thermolio::view::query_parameter(text, "rig");
}

void check_command(std::string_view text) {
  const auto parsed = thermolio::view::parse_command_request(text);
  if (parsed.request) {
    const std::string& v = parsed.request->verb;
    if (v != "start" && v != "stop" && v != "save" && v != "lio-reset" && v != "status") __builtin_trap();
  } else if (parsed.error.empty()) {
    __builtin_trap();
  }
  (void)thermolio::view::token_matches(text, "s3cret-token");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 3) {
    case 0: check_path(text); break;
    case 1: check_command(text); break;
    default: (void)thermolio::view::parse_page_message(text); break;
  }
  return 0;
}
