#pragma once
// The page's way to a rig's commands: the same path as thermolio-ctl (clients/ctl CommandClient on the
// thermolio/command topic), behind the operator token. Commands run one at a time on this object's own
// thread, since a rig may take seconds to answer (a save); the HTTP thread gets the answer through `done`.
// Without a token the gateway is read-only: every command is refused with 403.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "clients/view/HttpTypes.hpp"
#include "clients/view/Hub.hpp"
#include "common/dds/Participant.hpp"

namespace thermolio::view {

struct CommandGatewayConfig {
  double reply_timeout_s = 10.0;  // a save of a large model takes a few seconds
  std::size_t max_waiting_commands = 8;
};

class CommandGateway {
 public:
  // `token` empty: read-only. `participant` and `hub` must outlive this object.
  CommandGateway(dds::Participant& participant, const Hub& hub, std::string token,
                 CommandGatewayConfig config = {});
  ~CommandGateway();
  CommandGateway(const CommandGateway&) = delete;
  CommandGateway& operator=(const CommandGateway&) = delete;

  bool read_only() const { return token_.empty(); }
  // Checks token, rig and body at once (answering errors through `done` on the caller's thread); a valid
  // command is queued and `done` is called from the command thread with the rig's reply or a 504.
  void submit(const std::string& device_id, const std::string& authorization, const std::string& body,
              Respond done);

 private:
  struct Job {
    std::string device_id;
    dds_guid_t participant{};
    std::string verb;
    std::vector<std::pair<std::string, std::string>> arguments;
    Respond done;
  };
  void loop();

  dds::Participant& participant_;
  const Hub& hub_;
  std::string token_;
  CommandGatewayConfig config_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace thermolio::view
