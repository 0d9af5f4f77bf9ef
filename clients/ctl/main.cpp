// thermolio-ctl: lists the rigs of a DDS domain and sends them commands.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "clients/ctl/CommandClient.hpp"
#include "clients/ctl/FleetDirectory.hpp"
#include "common/dds/Error.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/util/Version.hpp"

namespace {

using thermolio::ctl::CommandClient;
using thermolio::ctl::CommandTimeout;
using thermolio::ctl::FleetDirectory;
using thermolio::ctl::RigEntry;
using Clock = std::chrono::steady_clock;

// Exit codes: 0 the rig(s) answered ok; 1 a rig answered with an error; 2 usage; 3 nobody answered in time.
constexpr int kExitOk = 0, kExitRigError = 1, kExitUsage = 2, kExitTimeout = 3;

std::string human_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024 && u < 4) {
    bytes /= 1024;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f %s", bytes, units[u]);
  return buf;
}

void print_summary_line(const thermolio::status::HealthSnapshot& h) {
  std::printf("%-20s %-9s up %8.1f s  cpu %5.1f %%  rss %10s  disk free %10s  site %s  version %s\n",
              h.device_id.c_str(), h.state.c_str(), h.uptime_s, h.cpu_percent, human_bytes(double(h.rss_bytes)).c_str(),
              human_bytes(double(h.disk_free_bytes)).c_str(), h.site.c_str(), h.software_version.c_str());
}

void print_status(const nlohmann::json& s) {
  std::printf("%s: %s, up %.1f s, cpu %.1f %%, rss %s, disk free %s\n", s.value("device_id", "?").c_str(),
              s.value("state", "?").c_str(), s.value("uptime_s", 0.0), s.value("cpu_percent", 0.0),
              human_bytes(s.value("rss_bytes", 0.0)).c_str(), human_bytes(s.value("disk_free_bytes", 0.0)).c_str());
  std::printf("  site %s, version %s, config %s (%s), LIO %s\n", s.value("site", "?").c_str(),
              s.value("software_version", "?").c_str(), s.value("config_source", "?").c_str(),
              s.value("config_hash", "").substr(0, 12).c_str(), s.value("lio_status", "?").c_str());
  for (const auto& sensor : s.value("sensors", nlohmann::json::array())) {
    std::printf("  %-8s %-15s %7.1f Hz  received %llu  dropped %llu  %s\n", sensor.value("name", "?").c_str(),
                sensor.value("state", "?").c_str(), sensor.value("rate_hz", 0.0),
                static_cast<unsigned long long>(sensor.value("received", 0ull)),
                static_cast<unsigned long long>(sensor.value("dropped", 0ull)), sensor.value("detail", "").c_str());
  }
  for (const auto& q : s.value("queues", nlohmann::json::array())) {
    std::printf("  queue %-12s %u/%u  dropped %llu\n", q.value("name", "?").c_str(), q.value("depth", 0u),
                q.value("capacity", 0u), static_cast<unsigned long long>(q.value("dropped", 0ull)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"thermolio-ctl: list the rigs in a DDS domain and command them.\n"
               "The DDS domain and profile come from CYCLONEDDS_URI unless --domain / --dds-profile say otherwise."};
  app.set_version_flag("--version", std::string(thermolio::util::software_version()));
  app.require_subcommand(1);
  std::string device, profile, site = "*";
  std::optional<uint32_t> domain;
  double timeout_s = 5.0;
  bool json = false;
  app.add_option("-d,--device", device, "Device id of the rig to address (default: the only rig in the domain)");
  app.add_option("--domain", domain, "DDS domain id (default: from CYCLONEDDS_URI)");
  app.add_option("--dds-profile", profile, "Cyclone DDS XML profile (default: CYCLONEDDS_URI)")->check(CLI::ExistingFile);
  app.add_option("--site", site, "DDS partition(s) to look in; '*' for every site")->capture_default_str();
  app.add_option("-t,--timeout", timeout_s, "Seconds to wait for rigs and replies")
      ->check(CLI::Range(0.1, 600.0))->capture_default_str();
  app.add_flag("--json", json, "Print machine-readable JSON");

  auto* list = app.add_subcommand("list", "Every rig in the domain with its health summary");
  auto* status = app.add_subcommand("status", "Detailed status of a rig (of every rig without --device)");
  auto* start = app.add_subcommand("start", "Start acquisition and processing");
  auto* stop = app.add_subcommand("stop", "Stop acquisition and processing");
  auto* save = app.add_subcommand("save", "Save the trajectory, map and configuration on the rig");
  std::string save_name;
  save->add_option("--name", save_name, "Folder name under the rig's output.directory");
  std::string save_trajectory;
  save->add_option("--trajectory", save_trajectory, "Also write the LIO trajectory (TUM) to this path on the rig");
  auto* lio_reset = app.add_subcommand("lio-reset", "Re-initialise the rig's LiDAR-inertial odometry (hold it still)");
  std::string reset_why;
  lio_reset->add_option("--why", reset_why, "Reason, for the rig's log");
  auto* set = app.add_subcommand("set", "Change run-time parameters: set KEY=VALUE [KEY=VALUE ...]");
  std::vector<std::string> assignments;
  set->add_option("assignments", assignments, "KEY=VALUE pairs (keys as in the daemon's config)")->required();
  auto* shutdown = app.add_subcommand("shutdown", "Shut the daemon down cleanly");
  auto* topics = app.add_subcommand("topics", "Print the topic catalogue (names, types, QoS) as a Markdown table");
  for (auto* sub : {list, status, start, stop, save, lio_reset, set, shutdown, topics}) sub->fallthrough();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }

  if (*topics) {
    std::printf("| topic | type | QoS | content |\n|---|---|---|---|\n");
    for (const auto& t : thermolio::dds::topic_catalogue()) {
      std::printf("| `%s` | `%s` | %s | %s%s |\n", std::string(t.name).c_str(), std::string(t.type_name).c_str(),
                  thermolio::dds::describe(t.qos).c_str(), std::string(t.content).c_str(),
                  t.raw ? " (off unless enabled)" : "");
    }
    return kExitOk;
  }

  std::string verb;
  std::vector<std::pair<std::string, std::string>> arguments;
  if (*status) verb = "status";
  if (*start) verb = "start";
  if (*stop) verb = "stop";
  if (*save) {
    verb = "save";
    if (!save_name.empty()) arguments.emplace_back("name", save_name);
    if (!save_trajectory.empty()) arguments.emplace_back("trajectory", save_trajectory);
  }
  if (*lio_reset) {
    verb = "lio-reset";
    if (!reset_why.empty()) arguments.emplace_back("why", reset_why);
  }
  if (*shutdown) verb = "shutdown";
  if (*set) {
    verb = "set-param";
    for (const auto& a : assignments) {
      const auto eq = a.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::fprintf(stderr, "thermolio-ctl: '%s' is not KEY=VALUE\n", a.c_str());
        return kExitUsage;
      }
      arguments.emplace_back(a.substr(0, eq), a.substr(eq + 1));
    }
  }

  try {
    thermolio::dds::ParticipantConfig pc;
    pc.domain_id = domain;
    pc.profile_path = profile;
    pc.partitions = {site};
    thermolio::dds::Participant participant(pc);
    FleetDirectory fleet(participant);
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));

    std::vector<const RigEntry*> targets;
    if (!device.empty()) {
      if (!fleet.wait_for(device, deadline)) {
        std::string seen;
        for (const auto* e : fleet.alive()) seen += (seen.empty() ? "" : ", ") + e->health.device_id;
        std::fprintf(stderr, "thermolio-ctl: no daemon with device id '%s' answered within %.1f s in domain %u (%s)\n",
                     device.c_str(), timeout_s, participant.domain_id(),
                     seen.empty() ? "no rigs seen" : ("rigs seen: " + seen).c_str());
        return kExitTimeout;
      }
      targets.push_back(fleet.find(device));
    } else {
      // Health is transient local: every live rig's latest sample arrives shortly after discovery.
      fleet.wait_for_any(deadline, std::chrono::milliseconds(list->parsed() ? 1000 : 500));
      targets = fleet.alive();
      if (targets.empty()) {
        std::fprintf(stderr, "thermolio-ctl: no daemon answered within %.1f s in domain %u\n", timeout_s,
                     participant.domain_id());
        return kExitTimeout;
      }
    }

    if (*list) {
      if (json) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto* e : targets) out.push_back(thermolio::status::to_json(e->health));
        std::cout << out.dump(2) << "\n";
      } else {
        for (const auto* e : targets) print_summary_line(e->health);
      }
      return kExitOk;
    }
    if (targets.size() > 1 && verb != "status") {
      std::string ids;
      for (const auto* e : targets) ids += (ids.empty() ? "" : ", ") + e->health.device_id;
      std::fprintf(stderr, "thermolio-ctl: several rigs answer (%s): choose one with --device\n", ids.c_str());
      return kExitUsage;
    }

    CommandClient client(participant, thermolio::ctl::make_client_id("ctl"));
    int exit_code = kExitOk;
    nlohmann::json outputs = nlohmann::json::array();
    for (const auto* target : targets) {
      const auto reply = client.call(target->health.device_id, target->participant, verb, arguments, deadline);
      if (!reply.ok) exit_code = kExitRigError;
      nlohmann::json payload = nlohmann::json::parse(reply.payload_json, nullptr, false);
      if (json) {
        outputs.push_back({{"device_id", reply.device_id}, {"ok", reply.ok}, {"message", reply.message},
                           {"result", payload.is_discarded() ? nlohmann::json(reply.payload_json) : payload}});
      } else if (!reply.ok) {
        std::fprintf(stderr, "%s: error: %s\n", reply.device_id.c_str(), reply.message.c_str());
      } else if (verb == "status" && payload.is_object()) {
        print_status(payload);
      } else {
        std::printf("%s: %s\n", reply.device_id.c_str(), reply.message.c_str());
      }
    }
    if (json) std::cout << (outputs.size() == 1 && !device.empty() ? outputs[0] : outputs).dump(2) << "\n";
    return exit_code;
  } catch (const CommandTimeout& e) {
    std::fprintf(stderr, "thermolio-ctl: %s within %.1f s\n", e.what(), timeout_s);
    return kExitTimeout;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-ctl: %s\n", e.what());
    return kExitRigError;
  }
}
