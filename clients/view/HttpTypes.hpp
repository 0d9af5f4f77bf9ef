#pragma once
// A request and a response as the API sees them, without the server library's types: the router, the static
// files and the command path are plain code that the unit tests and the fuzzer drive directly.
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

namespace thermolio::view {

struct HttpRequest {
  std::string method;         // "GET", "POST", ...
  std::string target;         // as sent: path and query, percent-encoded
  std::string authorization;  // the Authorization header, "" when absent
  std::string body;
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>>
      headers;  // extra headers (Cache-Control, Content-Disposition)
};

using Respond = std::function<void(HttpResponse)>;

// {"error": message} with `status`.
HttpResponse error_response(int status, const std::string& message);
HttpResponse json_response(const nlohmann::json& body, int status = 200);

}  // namespace thermolio::view
