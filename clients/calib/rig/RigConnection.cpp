#include "clients/calib/rig/RigConnection.hpp"

#include <unistd.h>

#include <cstdio>
#include <random>

namespace thermolio::calib_cli {

namespace {
using Clock = std::chrono::steady_clock;

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f s", s);
  return buf;
}

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}
}  // namespace

void RigConnectionOptions::add_to(CLI::App& app) {
  app.add_option("-d,--device", device, "Device id of the rig (default: the only rig in the domain)");
  app.add_option("--domain", domain, "DDS domain id (default: from CYCLONEDDS_URI)");
  app.add_option("--dds-profile", profile, "Cyclone DDS XML profile (default: CYCLONEDDS_URI)")
      ->check(CLI::ExistingFile);
  app.add_option("--site", site, "DDS partition(s) to look in; '*' for every site")->capture_default_str();
  app.add_option("-t,--timeout", timeout_s, "Seconds to wait for the rig and for each reply")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
}

RigConnection::RigConnection(const RigConnectionOptions& options) : options_(options) {
  char host[128] = {};
  gethostname(host, sizeof(host) - 1);
  std::random_device rd;
  client_id_ =
      "calib-" + std::string(host) + "-" + std::to_string(getpid()) + "-" + std::to_string(rd() % 100000);
  dds::ParticipantConfig pc;
  pc.domain_id = options_.domain;
  pc.profile_path = options_.profile;
  pc.partitions = {options_.site};
  participant_ = std::make_unique<dds::Participant>(pc);
  fleet_ = std::make_unique<ctl::FleetDirectory>(*participant_);
  const auto deadline = after(options_.timeout_s);
  const ctl::RigEntry* target = nullptr;
  if (!options_.device.empty()) {
    if (!fleet_->wait_for(options_.device, deadline)) {
      std::string seen;
      for (const auto* e : fleet_->alive()) seen += (seen.empty() ? "" : ", ") + e->health.device_id;
      throw RigUnreachable("no daemon with device id '" + options_.device + "' answered within " +
                           seconds_text(options_.timeout_s) + " in domain " +
                           std::to_string(participant_->domain_id()) + " (" +
                           (seen.empty() ? "no rigs seen" : "rigs seen: " + seen) + ")");
    }
    target = fleet_->find(options_.device);
  } else {
    fleet_->wait_for_any(deadline, std::chrono::milliseconds(500));
    const auto alive = fleet_->alive();
    if (alive.empty()) {
      throw RigUnreachable("no daemon answered within " + seconds_text(options_.timeout_s) + " in domain " +
                           std::to_string(participant_->domain_id()));
    }
    if (alive.size() > 1) {
      std::string ids;
      for (const auto* e : alive) ids += (ids.empty() ? "" : ", ") + e->health.device_id;
      throw RigUnreachable("several rigs answer (" + ids + "): choose one with --device");
    }
    target = alive.front();
  }
  device_id_ = target->health.device_id;
  device_participant_ = target->participant;
  client_ = std::make_unique<ctl::CommandClient>(*participant_, client_id_);
}

RigConnection::~RigConnection() = default;

RigReply RigConnection::call(const std::string& verb,
                             const std::vector<std::pair<std::string, std::string>>& arguments,
                             std::optional<double> timeout_s) {
  try {
    const ctl::Reply r = client_->call(device_id_, device_participant_, verb, arguments,
                                       after(timeout_s.value_or(options_.timeout_s)));
    RigReply out;
    out.ok = r.ok;
    out.message = r.message;
    out.payload = nlohmann::json::parse(r.payload_json, nullptr, false);
    if (out.payload.is_discarded()) out.payload = r.payload_json;
    return out;
  } catch (const ctl::CommandTimeout& e) {
    throw RigUnreachable(e.what());
  }
}

}  // namespace thermolio::calib_cli
