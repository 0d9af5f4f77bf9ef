#pragma once
// Every HTTP request but the WebSocket upgrade: the JSON API of PROTOCOL.md and the web app's files.
//   GET  /api/session                   mode (live/recording), read-only, version, recording range
//   GET  /api/rigs                      every rig heard (Hub::rigs_json)
//   GET  /api/clients                   per-page counters: bytes sent, drops (the bandwidth figures)
//   POST /api/rigs/<id>/command         CommandGateway (token, verb checks), answered from its thread
//   GET  /api/rigs/<id>/model.ply       the rig's current model, decoded and written as the daemon's PLY, on
//   a
//                                       thread of its own (one export at a time) so the sockets keep flowing
//   GET  anything else                  StaticFiles
// `respond` may be called from another thread; the server must make that safe.
#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "clients/view/HttpTypes.hpp"
#include "clients/view/Hub.hpp"
#include "clients/view/StaticFiles.hpp"
#include "clients/view/UrlText.hpp"

namespace thermolio::view {

class CommandGateway;

class ApiRouter {
 public:
  using SessionInfo = std::function<nlohmann::json()>;
  // `commands` null: no command path at all (a recording). All must outlive the router.
  ApiRouter(const Hub& hub, const StaticFiles& files, CommandGateway* commands, SessionInfo session);
  ~ApiRouter();
  ApiRouter(const ApiRouter&) = delete;
  ApiRouter& operator=(const ApiRouter&) = delete;

  void handle(const HttpRequest& request, Respond respond);

 private:
  void export_model(const std::string& device_id, Respond respond);

  const Hub& hub_;
  const StaticFiles& files_;
  CommandGateway* commands_;
  SessionInfo session_;
  std::atomic<bool> exporting_{false};
  std::thread export_thread_;
};

// The rig's model as PLY bytes (fusion::decode_tile, mapio::write_ply). Throws on a tile that does not
// decode.
std::string model_ply(const ModelSnapshot& model);

}  // namespace thermolio::view
