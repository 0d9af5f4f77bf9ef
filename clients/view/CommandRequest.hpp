#pragma once
// A page's command, checked before it goes near a rig: the body of POST /api/rigs/<id>/command
// ({"verb": ..., "arguments": {...}}) and the operator token of its Authorization header. Only the verbs a
// page offers pass (start, stop, save with a name, lio-reset with a reason, status); everything else — other
// verbs such as shutdown or set-param, unknown arguments, non-string values, oversize text — is refused here
// with the reason, so a hostile page cannot reach a verb the viewer does not offer.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace thermolio::view {

struct CommandRequest {
  std::string verb;
  std::vector<std::pair<std::string, std::string>> arguments;
};

struct CommandParse {
  std::optional<CommandRequest> request;
  std::string error;  // why not, when !request
};

CommandParse parse_command_request(std::string_view body);

// "Bearer <token>" against the gateway's token, in time independent of where they differ.
bool token_matches(std::string_view authorization, std::string_view token);

// The operator token from its file: the first line, surrounding white space removed. Throws
// std::runtime_error naming the file when it cannot be read or holds no token.
std::string read_token_file(const std::string& path);

}  // namespace thermolio::view
