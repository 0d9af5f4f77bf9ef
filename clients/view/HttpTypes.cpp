#include "clients/view/HttpTypes.hpp"

#include <nlohmann/json.hpp>

namespace thermolio::view {

HttpResponse error_response(int status, const std::string& message) {
  return json_response(nlohmann::json{{"error", message}}, status);
}

HttpResponse json_response(const nlohmann::json& body, int status) {
  HttpResponse r;
  r.status = status;
  // Invalid UTF-8 in what a request named (a path, a rig id) becomes U+FFFD instead of an exception.
  r.body = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  r.headers.emplace_back("Cache-Control", "no-store");
  return r;
}

}  // namespace thermolio::view
