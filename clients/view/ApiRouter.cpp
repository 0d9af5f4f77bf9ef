#include "clients/view/ApiRouter.hpp"

#include <spdlog/spdlog.h>

#include <sstream>
#include <thread>

#include "clients/view/CommandGateway.hpp"
#include "common/fusion/TileCodec.hpp"
#include "common/mapio/PlyWriter.hpp"

namespace thermolio::view {
namespace {

// "/api/rigs/<id>/<what>": the decoded id and <what>; nullopt when the path is not of that shape.
std::optional<std::pair<std::string, std::string>> rig_route(std::string_view path) {
  constexpr std::string_view kPrefix = "/api/rigs/";
  if (path.substr(0, kPrefix.size()) != kPrefix) return std::nullopt;
  const std::string_view rest = path.substr(kPrefix.size());
  const auto slash = rest.find('/');
  if (slash == std::string_view::npos || slash == 0) return std::nullopt;
  std::optional<std::string> id = percent_decode(rest.substr(0, slash));
  if (!id || id->empty()) return std::nullopt;
  return std::make_pair(std::move(*id), std::string(rest.substr(slash + 1)));
}

}  // namespace

ApiRouter::ApiRouter(const Hub& hub, const StaticFiles& files, CommandGateway* commands, SessionInfo session)
    : hub_(hub), files_(files), commands_(commands), session_(std::move(session)) {}

ApiRouter::~ApiRouter() {
  if (export_thread_.joinable()) export_thread_.join();
}

void ApiRouter::handle(const HttpRequest& request, Respond respond) {
  const std::string_view path = target_path(request.target);
  const bool get = request.method == "GET" || request.method == "HEAD";
  if (path.substr(0, 5) != "/api/" && path != "/api") {
    if (!get)
      return respond(error_response(
          405, request.method.substr(0, 16) + " is not allowed on " + std::string(path.substr(0, 200))));
    return respond(files_.serve(path));
  }
  if (path == "/api/session" || path == "/api/rigs" || path == "/api/clients") {
    if (!get) return respond(error_response(405, std::string(path) + " answers GET only"));
    if (path == "/api/session") return respond(json_response(session_()));
    if (path == "/api/rigs") return respond(json_response(hub_.rigs_json()));
    return respond(json_response(hub_.pages_json()));
  }
  if (const auto route = rig_route(path)) {
    const auto& [device_id, what] = *route;
    if (what == "command") {
      if (request.method != "POST") return respond(error_response(405, "commands are sent with POST"));
      if (!commands_) return respond(error_response(403, "a recording takes no commands"));
      return commands_->submit(device_id, request.authorization, request.body, std::move(respond));
    }
    if (what == "model.ply") {
      if (!get) return respond(error_response(405, "model.ply answers GET only"));
      return export_model(device_id, std::move(respond));
    }
  }
  return respond(
      error_response(404, "no API " + std::string(path.substr(0, 200)) +
                              " (GET /api/session, /api/rigs, /api/clients, /api/rigs/<id>/model.ply;"
                              " POST /api/rigs/<id>/command)"));
}

void ApiRouter::export_model(const std::string& device_id, Respond respond) {
  std::optional<ModelSnapshot> model = hub_.model(device_id);
  if (!model)
    return respond(error_response(404, "no rig \"" + device_id.substr(0, 64) + "\" has been heard from"));
  if (model->tiles.empty()) return respond(error_response(404, "rig " + device_id + " has no model yet"));
  if (exporting_.exchange(true))
    return respond(error_response(503, "a model export is already running; try again"));
  if (export_thread_.joinable()) export_thread_.join();  // the previous export, finished
  export_thread_ = std::thread([this, snapshot = std::move(*model), respond = std::move(respond)]() mutable {
    try {
      HttpResponse r;
      r.content_type = "application/octet-stream";
      r.body = model_ply(snapshot);
      r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + snapshot.device_id + "-" +
                                                        snapshot.session_id + ".ply\"");
      respond(std::move(r));
    } catch (const std::exception& e) {
      spdlog::warn("model export of {}: {}", snapshot.device_id, e.what());
      respond(error_response(500, std::string("model export failed: ") + e.what()));
    }
    exporting_ = false;
  });
}

std::string model_ply(const ModelSnapshot& model) {
  std::vector<fusion::VoxelRecord> voxels;
  for (const StoredTile& tile : model.tiles) {
    const std::vector<fusion::VoxelRecord> v = fusion::decode_tile(tile.draco(), tile.stamp_ns);
    voxels.insert(voxels.end(), v.begin(), v.end());
  }
  std::ostringstream bytes;
  mapio::write_ply(bytes, voxels, {}, "model.ply of " + model.device_id);
  return std::move(bytes).str();
}

}  // namespace thermolio::view
