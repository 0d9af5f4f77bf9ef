#pragma once
// thermolio-calib's link to a live rig: the DDS participant, the rig chosen as thermolio-ctl chooses it
// (--device, or the only rig in the domain) and its commands through thermolio-ctl's CommandClient.
#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "clients/ctl/CommandClient.hpp"
#include "clients/ctl/FleetDirectory.hpp"
#include "common/dds/Participant.hpp"

namespace thermolio::calib_cli {

struct RigConnectionOptions {
  std::string device;  // empty: the only rig in the domain
  std::optional<uint32_t> domain;
  std::string profile;
  std::string site = "*";
  double timeout_s = 10.0;  // to find the rig, and per command

  // Adds --device, --domain, --dds-profile, --site, --timeout to `app`.
  void add_to(CLI::App& app);
};

// No rig answered, several did without --device, or a reply did not come in time.
class RigUnreachable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RigReply {
  bool ok = false;
  std::string message;
  nlohmann::json payload;  // the reply's payload_json parsed (a string when it was not JSON)
};

class RigConnection {
 public:
  // Joins the domain and finds the rig. Throws RigUnreachable.
  explicit RigConnection(const RigConnectionOptions& options);
  ~RigConnection();

  const std::string& device_id() const noexcept { return device_id_; }
  dds::Participant& participant() { return *participant_; }
  // One command, waiting at most the options' timeout (or `timeout_s` when given). Throws RigUnreachable.
  RigReply call(const std::string& verb, const std::vector<std::pair<std::string, std::string>>& arguments,
                std::optional<double> timeout_s = std::nullopt);
  // A client id for the rig's log and the rig file's applied_by: "calib-HOST-PID".
  const std::string& client_id() const noexcept { return client_id_; }

 private:
  RigConnectionOptions options_;
  std::string client_id_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<ctl::FleetDirectory> fleet_;
  std::unique_ptr<ctl::CommandClient> client_;
  std::string device_id_;
  dds_guid_t device_participant_{};
};

}  // namespace thermolio::calib_cli
