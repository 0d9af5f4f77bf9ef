#include "clients/view/CommandGateway.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "clients/ctl/CommandClient.hpp"
#include "clients/view/CommandRequest.hpp"

namespace thermolio::view {
CommandGateway::CommandGateway(dds::Participant& participant, const Hub& hub, std::string token,
                               CommandGatewayConfig config)
    : participant_(participant), hub_(hub), token_(std::move(token)), config_(config) {
  if (!read_only()) thread_ = std::thread([this] { loop(); });
}

CommandGateway::~CommandGateway() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  for (Job& job : jobs_) job.done(error_response(503, "the viewer is shutting down"));
}

void CommandGateway::submit(const std::string& device_id, const std::string& authorization,
                            const std::string& body, Respond done) {
  if (read_only())
    return done(
        error_response(403, "this viewer is read-only: it was started without --operator-token-file"));
  if (!token_matches(authorization, token_))
    return done(error_response(
        401, authorization.empty() ? "the command needs the operator token" : "wrong operator token"));
  const std::optional<RigAddress> rig = hub_.rig_address(device_id);
  if (!rig)
    return done(error_response(404, "no rig \"" + device_id.substr(0, 64) + "\" has been heard from"));
  CommandParse parsed = parse_command_request(body);
  if (!parsed.request) return done(error_response(400, parsed.error));
  {
    std::lock_guard lock(mutex_);
    if (jobs_.size() >= config_.max_waiting_commands)
      return done(error_response(503, "too many commands waiting; try again"));
    jobs_.push_back({rig->device_id, rig->participant, std::move(parsed.request->verb),
                     std::move(parsed.request->arguments), std::move(done)});
  }
  wake_.notify_one();
}

void CommandGateway::loop() {
  ctl::CommandClient client(participant_, ctl::make_client_id("view"));
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
      if (stop_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(config_.reply_timeout_s));
    try {
      const ctl::Reply reply = client.call(job.device_id, job.participant, job.verb, job.arguments, deadline);
      nlohmann::json payload = reply.payload_json.empty()
                                   ? nlohmann::json(nullptr)
                                   : nlohmann::json::parse(reply.payload_json, nullptr, false);
      if (payload.is_discarded()) payload = reply.payload_json;
      spdlog::info("command {} to {}: {} {}", job.verb, job.device_id, reply.ok ? "ok" : "refused",
                   reply.message);
      job.done(json_response({{"request_id", reply.request_id},
                              {"device_id", reply.device_id},
                              {"verb", job.verb},
                              {"ok", reply.ok},
                              {"message", reply.message},
                              {"payload", payload}}));
    } catch (const ctl::CommandTimeout& e) {
      job.done(json_response({{"device_id", job.device_id}, {"verb", job.verb}, {"error", e.what()}}, 504));
    } catch (const std::exception& e) {
      job.done(error_response(500, std::string("command failed: ") + e.what()));
    }
  }
}

}  // namespace thermolio::view
