#pragma once
// Sends one command to one rig and waits for its reply. Before sending, it waits until that rig's own
// command reader and reply writer are matched (by participant GUID from its Health), so a command is
// never written into the void and a reply never missed.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/Writer.hpp"

namespace thermolio::ctl {

struct Reply {
  std::string device_id;
  bool ok = false;
  std::string message;
  std::string payload_json;
  std::string request_id;  // the request this answers (client id + counter)
};

class CommandTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A client id unique to this process: "<program>-<host>-<pid>-<random>" (a rig answers requests by it).
std::string make_client_id(const std::string& program);

class CommandClient {
 public:
  CommandClient(dds::Participant& participant, std::string client_id);

  // Throws CommandTimeout when the rig's endpoints do not match or no reply arrives before the deadline.
  Reply call(const std::string& device_id, const dds_guid_t& device_participant, const std::string& verb,
             const std::vector<std::pair<std::string, std::string>>& arguments,
             std::chrono::steady_clock::time_point deadline);

 private:
  std::string client_id_;
  uint64_t counter_ = 0;
  dds::Writer<thermolio_msg_Command> commands_;
  dds::Reader<thermolio_msg_CommandReply> replies_;
};

}  // namespace thermolio::ctl
