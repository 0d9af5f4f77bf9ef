#include "clients/ctl/CommandClient.hpp"

#include <unistd.h>

#include <random>
#include <thread>

#include "common/util/Time.hpp"

namespace thermolio::ctl {

std::string make_client_id(const std::string& program) {
  char host[128] = {};
  gethostname(host, sizeof(host) - 1);
  std::random_device rd;
  return program + "-" + std::string(host) + "-" + std::to_string(getpid()) + "-" + std::to_string(rd() % 100000);
}

namespace {
constexpr auto kResendInterval = std::chrono::milliseconds(1000);
}  // namespace

CommandClient::CommandClient(dds::Participant& participant, std::string client_id)
    : client_id_(std::move(client_id)), commands_(participant), replies_(participant) {}

Reply CommandClient::call(const std::string& device_id, const dds_guid_t& device_participant, const std::string& verb,
                          const std::vector<std::pair<std::string, std::string>>& arguments,
                          std::chrono::steady_clock::time_point deadline) {
  // Discovery of endpoints completes a little after discovery of the participant: wait for both sides.
  while (!(dds::contains(commands_.matched_participants(), device_participant) &&
           dds::contains(replies_.matched_participants(), device_participant))) {
    if (std::chrono::steady_clock::now() >= deadline) {
      throw CommandTimeout("rig '" + device_id + "' is visible but its command endpoints did not match in time");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  const std::string request_id = client_id_ + "-" + std::to_string(++counter_);
  std::vector<thermolio_msg_KeyValue> args;
  args.reserve(arguments.size());
  for (const auto& [k, v] : arguments) args.push_back({dds::borrow(k), dds::borrow(v)});
  thermolio_msg_Command cmd{};
  cmd.device_id = dds::borrow(device_id);
  cmd.request_id = dds::borrow(request_id);
  cmd.client_id = dds::borrow(client_id_);
  cmd.stamp_ns = util::now_ns();
  cmd.verb = dds::borrow(verb);
  cmd.arguments = dds::borrow_sequence<dds_sequence_thermolio_msg_KeyValue>(std::span(args));
  commands_.write(cmd);
  // A command written before the rig's reader matched our writer can be lost (volatile). Resend the same
  // request until its reply arrives: the rig answers a resent request from its reply cache.
  auto next_resend = std::chrono::steady_clock::now() + kResendInterval;

  for (;;) {
    for (const auto& r : replies_.take(16)) {
      if (!r.meta.valid_data || dds::view(r.sample->request_id) != request_id) continue;
      return Reply{std::string(dds::view(r.sample->device_id)), r.sample->ok,
                   std::string(dds::view(r.sample->message)), std::string(dds::view(r.sample->payload_json)),
                   request_id};
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      throw CommandTimeout("no reply from rig '" + device_id + "' to '" + verb + "' (request " + request_id + ")");
    }
    if (now >= next_resend) {
      commands_.write(cmd);
      next_resend = now + kResendInterval;
    }
    replies_.wait(std::min<std::chrono::nanoseconds>(deadline - now, std::chrono::milliseconds(100)));
  }
}

}  // namespace thermolio::ctl
