// thermolio-calib show | apply | rollback | accept-online | capture: the rig calibration a live daemon has in force, over the
// daemon's calib-* commands (daemon/calib/CalibrationService.hpp) through thermolio-ctl's command client.
#include "clients/calib/rig/RigCommand.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "clients/calib/rig/RigConnection.hpp"
#include "common/dds/Reader.hpp"
#include "common/rig/RigCalibration.hpp"

namespace thermolio::calib_cli {

namespace {

// The daemon's command server takes arguments of at most 4096 characters: a rig file goes in parts of one
// key, which the daemon joins in order.
constexpr std::size_t kRigYamlPartChars = 4000;
constexpr std::size_t kMaxRigFileBytes = 256 * 1024;  // the daemon's own bound (CalibrationStoreConfig)
constexpr double kCapturePollPeriodS = 0.5;

struct Common {
  RigConnectionOptions rig;
  bool json = false;
};

void add_common(CLI::App& app, Common& c) {
  c.rig.add_to(app);
  app.add_flag("--json", c.json, "Print one JSON object on stdout (nothing else)");
}

// One JSON object for a reply: the device, ok, the message and the payload's fields.
nlohmann::json reply_json(const std::string& device_id, const RigReply& r) {
  nlohmann::json j = r.payload.is_object() ? r.payload : nlohmann::json::object();
  j["device_id"] = device_id;
  j["ok"] = r.ok;
  j["message"] = r.message;
  return j;
}

// Runs `body`, turning an unreachable rig into exit code 2 (the rig given does not answer).
int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const RigUnreachable& e) {
    std::fprintf(stderr, "thermolio-calib: %s\n", e.what());
    return kExitBadInput;
  }
}

std::string revision_text(const nlohmann::json& v) {
  return v.is_number() ? std::to_string(v.get<int64_t>()) : "none";
}

int show_from_topic(const Common& c, RigConnection& rig) {
  dds::Reader<thermolio_msg_Calibration> reader(rig.participant());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(c.rig.timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    reader.wait(std::chrono::milliseconds(100));
    for (const auto& s : reader.take()) {
      if (!s.meta.valid_data || dds::view(s.sample->device_id) != rig.device_id()) continue;
      const std::string yaml(dds::view(s.sample->rig_yaml));
      nlohmann::json j{{"device_id", rig.device_id()},
                       {"topic", "thermolio/calibration"},
                       {"version", std::string(dds::view(s.sample->version))},
                       {"stamp_ns", s.sample->stamp_ns},
                       {"fx_px", s.sample->camera.fx_px},
                       {"fy_px", s.sample->camera.fy_px},
                       {"width_px", s.sample->camera.width_px},
                       {"height_px", s.sample->camera.height_px},
                       {"T_cam_lidar_translation_m",
                        {s.sample->lidar_to_camera.translation_m.x, s.sample->lidar_to_camera.translation_m.y,
                         s.sample->lidar_to_camera.translation_m.z}},
                       {"rig_yaml", yaml}};
      try {
        j["revision"] =
            rig::RigCalibration::from_yaml(yaml, "thermolio/calibration rig_yaml").calibration.revision;
      } catch (const std::exception& e) {
        j["revision"] = nullptr;
        j["error"] = e.what();
      }
      if (c.json) {
        std::cout << j.dump(2) << "\n";
      } else {
        std::printf("%s: thermolio/calibration %s (revision %s), %u x %u px, fx %.3f fy %.3f px\n",
                    rig.device_id().c_str(), j["version"].get<std::string>().c_str(),
                    revision_text(j["revision"]).c_str(), s.sample->camera.width_px,
                    s.sample->camera.height_px, s.sample->camera.fx_px, s.sample->camera.fy_px);
      }
      return j.contains("error") ? kExitBadInput : kExitOk;
    }
  }
  std::fprintf(stderr, "thermolio-calib: no thermolio/calibration sample from '%s' within %.1f s\n",
               rig.device_id().c_str(), c.rig.timeout_s);
  return kExitBadInput;
}

Subcommand add_show(CLI::App& parent) {
  auto c = std::make_shared<Common>();
  auto topic = std::make_shared<bool>(false);
  auto yaml = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand(
      "show", "The rig calibration a live daemon has in force: revision, provenance, rig file (calib-show)");
  add_common(*app, *c);
  app->add_flag("--topic", *topic,
                "Read it from thermolio/calibration (what subscribers see) instead of asking");
  app->add_flag("--yaml", *yaml, "Print only the rig file in force on stdout");
  return {app, [c, topic, yaml] {
            return guarded([&] {
              RigConnection rig(c->rig);
              if (*topic) return show_from_topic(*c, rig);
              const RigReply r = rig.call("calib-show", {});
              if (c->json) {
                std::cout << reply_json(rig.device_id(), r).dump(2) << "\n";
              } else if (!r.ok) {
                std::fprintf(stderr, "%s: error: %s\n", rig.device_id().c_str(), r.message.c_str());
              } else if (*yaml) {
                std::cout << r.payload.value("rig_yaml", "");
              } else {
                const nlohmann::json& p = r.payload;
                const nlohmann::json prov = p.value("provenance", nlohmann::json::object());
                std::printf("%s: %s\n", rig.device_id().c_str(), r.message.c_str());
                const std::string applied = prov.value("applied_utc", "");
                if (applied.empty()) {
                  std::printf("  rig file %s, never changed through a daemon\n",
                              p.value("rig_file", "?").c_str());
                } else {
                  std::printf("  rig file %s, applied %s by %s, replaces revision %s\n",
                              p.value("rig_file", "?").c_str(), applied.c_str(),
                              prov.value("applied_by", "-").c_str(),
                              revision_text(prov.value("replaces_revision", nlohmann::json())).c_str());
                }
                std::printf("  previous revision kept: %s; fusion fuses with revision %s\n",
                            revision_text(p.value("previous_revision", nlohmann::json())).c_str(),
                            revision_text(p.value("fusion_revision", nlohmann::json())).c_str());
              }
              return r.ok ? kExitOk : kExitRefused;
            });
          }};
}

std::string read_rig_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the rig file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > kMaxRigFileBytes) {
    throw std::invalid_argument(path + ": " + std::to_string(text.str().size()) +
                                " bytes, a rig file is at most " + std::to_string(kMaxRigFileBytes));
  }
  return text.str();
}

int print_change(const Common& c, RigConnection& rig, const RigReply& r) {
  if (c.json) {
    std::cout << reply_json(rig.device_id(), r).dump(2) << "\n";
  } else if (r.ok) {
    std::printf("%s: %s\n", rig.device_id().c_str(), r.message.c_str());
    for (const auto& n : r.payload.value("notes", nlohmann::json::array())) {
      std::printf("  note: %s\n", n.get<std::string>().c_str());
    }
  } else {
    std::fprintf(stderr, "%s: %s\n", rig.device_id().c_str(), r.message.c_str());
  }
  return r.ok ? kExitOk : kExitRefused;
}

int apply_yaml(const Common& c, RigConnection& rig, const std::string& text) {
  std::vector<std::pair<std::string, std::string>> args;
  // The daemon validates (it names the key of a bad value) and is the only judge of compatibility.
  for (std::size_t at = 0; at < text.size(); at += kRigYamlPartChars) {
    args.emplace_back("rig_yaml", text.substr(at, kRigYamlPartChars));
  }
  if (args.empty()) args.emplace_back("rig_yaml", "");
  args.emplace_back("by", rig.client_id());
  return print_change(c, rig, rig.call("calib-apply", args));
}

Subcommand add_apply(CLI::App& parent) {
  auto c = std::make_shared<Common>();
  auto file = std::make_shared<std::string>();
  CLI::App* app = parent.add_subcommand(
      "apply",
      "Put a rig file in force on a live daemon (calib-apply): validated, revision + 1, previous kept");
  add_common(*app, *c);
  app->add_option("rig", *file, "The rig file (common/rig/README.md)")->required();
  return {app, [c, file] {
            std::string text;
            try {
              text = read_rig_file(*file);
            } catch (const std::exception& e) {
              std::fprintf(stderr, "thermolio-calib: %s\n", e.what());
              return kExitBadInput;
            }
            return guarded([&] {
              RigConnection rig(c->rig);
              return apply_yaml(*c, rig, text);
            });
          }};
}

Subcommand add_rollback(CLI::App& parent) {
  auto c = std::make_shared<Common>();
  CLI::App* app = parent.add_subcommand(
      "rollback", "Put the previous rig calibration back in force on a live daemon, as a new revision");
  add_common(*app, *c);
  return {app, [c] {
            return guarded([&] {
              RigConnection rig(c->rig);
              return print_change(*c, rig, rig.call("calib-rollback", {{"by", rig.client_id()}}));
            });
          }};
}

Subcommand add_accept_online(CLI::App& parent) {
  auto c = std::make_shared<Common>();
  CLI::App* app = parent.add_subcommand(
      "accept-online",
      "Put the rig calibration the daemon's online refinement proposed (calibration.online, mode propose; "
      "`show` lists it as online_proposal) in force, as a new revision `rollback` undoes");
  add_common(*app, *c);
  return {app, [c] {
            return guarded([&] {
              RigConnection rig(c->rig);
              return print_change(*c, rig, rig.call("calib-accept-online", {{"by", rig.client_id()}}));
            });
          }};
}

struct CaptureOptions {
  std::string procedure;
  double duration_s = 15.0;
  double solve_timeout_s = 600.0;
  bool apply = false;
};

Subcommand add_capture(CLI::App& parent) {
  auto c = std::make_shared<Common>();
  auto o = std::make_shared<CaptureOptions>();
  CLI::App* app = parent.add_subcommand("capture",
                                        "Record a live rig's raw LiDAR/IMU/thermal streams into an MCAP on "
                                        "the rig (calib-capture) for an offline "
                                        "procedure, or solved on the rig where a solver is registered");
  add_common(*app, *c);
  app->add_option("--procedure", o->procedure, "What the capture is for")
      ->required()
      ->check(CLI::IsMember({"extrinsic", "intrinsic", "radiometric"}));
  app->add_option("--duration-s", o->duration_s, "Seconds to record (the paper's static scan: 15)")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  app->add_option("--solve-timeout-s", o->solve_timeout_s,
                  "Seconds to wait for the rig's solver after the capture")
      ->check(CLI::Range(1.0, 7200.0))
      ->capture_default_str();
  app->add_flag("--apply", o->apply, "Apply the rig the solver proposes when it succeeded (calib-apply)");
  return {app, [c, o] {
            return guarded([&] {
              RigConnection rig(c->rig);
              char duration[32];
              std::snprintf(duration, sizeof(duration), "%g", o->duration_s);
              const RigReply started =
                  rig.call("calib-capture",
                           {{"procedure", o->procedure}, {"duration_s", duration}, {"by", rig.client_id()}});
              if (!started.ok) return print_change(*c, rig, started);
              std::fprintf(stderr, "%s: %s\n", rig.device_id().c_str(), started.message.c_str());
              const uint64_t id = started.payload.value("id", uint64_t{0});
              const auto deadline =
                  std::chrono::steady_clock::now() +
                  std::chrono::duration<double>(o->duration_s + o->solve_timeout_s + c->rig.timeout_s);
              RigReply status;
              while (true) {
                std::this_thread::sleep_for(std::chrono::duration<double>(kCapturePollPeriodS));
                status = rig.call("calib-capture-status", {});
                const nlohmann::json& p = status.payload;
                if (!status.ok || p.value("id", uint64_t{0}) != id) {
                  std::fprintf(stderr, "%s: capture %llu: %s\n", rig.device_id().c_str(),
                               static_cast<unsigned long long>(id), status.message.c_str());
                  return kExitRefused;
                }
                const std::string state = p.value("state", "?");
                const nlohmann::json counts = p.value("counts", nlohmann::json::object());
                std::fprintf(stderr, "capture %llu: %s %.1f / %.1f s, lidar %llu, imu %llu, thermal %llu\n",
                             static_cast<unsigned long long>(id), state.c_str(), p.value("elapsed_s", 0.0),
                             p.value("duration_s", 0.0),
                             static_cast<unsigned long long>(counts.value("raw/lidar", uint64_t{0})),
                             static_cast<unsigned long long>(counts.value("raw/imu", uint64_t{0})),
                             static_cast<unsigned long long>(counts.value("raw/thermal", uint64_t{0})));
                if (state != "recording" && state != "solving") break;
                if (std::chrono::steady_clock::now() > deadline) {
                  std::fprintf(stderr, "thermolio-calib: capture %llu still %s after %.0f s\n",
                               static_cast<unsigned long long>(id), state.c_str(),
                               o->duration_s + o->solve_timeout_s);
                  return kExitRefused;
                }
              }
              nlohmann::json out = reply_json(rig.device_id(), status);
              const nlohmann::json& p = status.payload;
              const bool captured = p.value("state", "") == "done";
              const nlohmann::json solution = p.value("solution", nlohmann::json());
              bool ok = captured && (!solution.is_object() || solution.value("ok", false));
              out["ok"] = ok;
              if (ok && o->apply) {
                if (!solution.is_object() || !solution["proposed_rig_yaml"].is_string()) {
                  out["applied"] = nullptr;
                  out["message"] = "captured; no solver on the rig proposed a rig to apply (--apply)";
                  ok = false;
                } else {
                  std::vector<std::pair<std::string, std::string>> args;
                  const std::string text = solution["proposed_rig_yaml"].get<std::string>();
                  for (std::size_t at = 0; at < text.size(); at += kRigYamlPartChars) {
                    args.emplace_back("rig_yaml", text.substr(at, kRigYamlPartChars));
                  }
                  args.emplace_back("by", rig.client_id());
                  const RigReply applied = rig.call("calib-apply", args);
                  out["applied"] = reply_json(rig.device_id(), applied);
                  ok = applied.ok;
                }
              }
              if (c->json) {
                std::cout << out.dump(2) << "\n";
              } else if (captured) {
                std::printf(
                    "%s: capture %llu done: %s, %llu lidar packets, %llu IMU samples, %llu thermal frames, "
                    "stamps %lld .. %lld ns\n",
                    rig.device_id().c_str(), static_cast<unsigned long long>(id),
                    p.value("file", "?").c_str(),
                    static_cast<unsigned long long>(p["counts"].value("raw/lidar", uint64_t{0})),
                    static_cast<unsigned long long>(p["counts"].value("raw/imu", uint64_t{0})),
                    static_cast<unsigned long long>(p["counts"].value("raw/thermal", uint64_t{0})),
                    static_cast<long long>(p.value("first_stamp_ns", int64_t{0})),
                    static_cast<long long>(p.value("last_stamp_ns", int64_t{0})));
                if (solution.is_object())
                  std::printf("  solved on the rig: %s\n", solution.value("verdict", "").c_str());
                if (out.contains("applied") && out["applied"].is_object()) {
                  std::printf("  %s\n", out["applied"].value("message", "").c_str());
                }
              } else {
                std::fprintf(stderr, "%s: capture %llu failed: %s\n", rig.device_id().c_str(),
                             static_cast<unsigned long long>(id), p.value("error", "").c_str());
              }
              return ok ? kExitOk : kExitRefused;
            });
          }};
}

}  // namespace

std::vector<Subcommand> add_rig_commands(CLI::App& parent) {
  return {add_show(parent), add_apply(parent), add_rollback(parent), add_accept_online(parent), add_capture(parent)};
}

}  // namespace thermolio::calib_cli
