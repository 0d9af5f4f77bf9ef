#include "clients/calib/radiometric/LiveCapture.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

namespace thermolio::calib_cli {

LiveCaptureResult capture_on_rig(const RigConnectionOptions& rig_options, double duration_s) {
  RigConnection rig(rig_options);
  const RigReply shown = rig.call("calib-show", {});
  if (!shown.ok || !shown.payload.is_object() || !shown.payload["rig_yaml"].is_string())
    throw LiveCaptureFailed(rig.device_id() + ": calib-show: " + shown.message);
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.3f", duration_s);
  const RigReply started =
      rig.call("calib-capture", {{"procedure", "radiometric"}, {"duration_s", duration}, {"by", rig.client_id()}});
  if (!started.ok) throw LiveCaptureFailed(rig.device_id() + ": calib-capture refused: " + started.message);
  std::fprintf(stderr, "thermolio-calib radiometric: %s: %s\n", rig.device_id().c_str(), started.message.c_str());
  const auto id = started.payload.value("id", std::uint64_t{0});
  // The capture's length, then a solver the integrator may have registered on the rig, and the command time.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(duration_s + 600.0 + rig_options.timeout_s);
  auto next_progress = std::chrono::steady_clock::now();
  while (true) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const RigReply status = rig.call("calib-capture-status", {});
    const nlohmann::json& p = status.payload;
    if (!status.ok || !p.is_object() || p.value("id", std::uint64_t{0}) != id)
      throw LiveCaptureFailed(rig.device_id() + ": capture " + std::to_string(id) + ": " + status.message);
    const std::string state = p.value("state", "?");
    if (state == "recording" || state == "solving") {
      if (std::chrono::steady_clock::now() >= next_progress) {
        const nlohmann::json counts = p.value("counts", nlohmann::json::object());
        std::fprintf(stderr, "thermolio-calib radiometric: capture %llu %s %.0f / %.0f s, %llu thermal frames\n",
                     static_cast<unsigned long long>(id), state.c_str(), p.value("elapsed_s", 0.0),
                     p.value("duration_s", duration_s),
                     static_cast<unsigned long long>(counts.value("raw/thermal", std::uint64_t{0})));
        next_progress += std::chrono::seconds(5);
      }
      if (std::chrono::steady_clock::now() > deadline)
        throw LiveCaptureFailed(rig.device_id() + ": capture " + std::to_string(id) + " still " + state);
      continue;
    }
    if (state != "done")
      throw LiveCaptureFailed(rig.device_id() + ": capture " + std::to_string(id) + " " + state + ": " +
                              p.value("error", status.message));
    LiveCaptureResult r;
    r.device_id = rig.device_id();
    r.rig_yaml = shown.payload["rig_yaml"].get<std::string>();
    r.file = p.value("file", "");
    r.status = p;
    if (r.file.empty()) throw LiveCaptureFailed(rig.device_id() + ": capture " + std::to_string(id) + " names no file");
    return r;
  }
}

}  // namespace thermolio::calib_cli
