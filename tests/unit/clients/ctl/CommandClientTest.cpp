// CommandClient against a stand-in rig built from raw DDS endpoints (a Command reader and a CommandReply
// writer on a participant of its own), not the daemon's CommandServer: the request the rig receives carries
// the verb, arguments and client id given; the reply handed back is the one with the request's id (a stale
// reply to another request is skipped); a request lost before the rig answered is resent; and a rig without
// command endpoints or without an answer ends in CommandTimeout by the deadline.
#include "clients/ctl/CommandClient.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tests/unit/common/dds/LoopbackDomain.hpp"

namespace thermolio::ctl {
namespace {

using Clock = std::chrono::steady_clock;

struct SeenCommand {
  std::string device_id, request_id, client_id, verb;
  std::vector<std::pair<std::string, std::string>> arguments;
};

// Answers each command it takes (but skips the first `ignore_first` it sees, as if they were lost), after
// first sending a reply with a wrong request id. Runs on its own thread until destroyed.
class AnsweringRig {
 public:
  explicit AnsweringRig(int ignore_first = 0, bool answer = true) : ignore_first_(ignore_first), answer_(answer) {
    thread_ = std::thread([this] { run(); });
  }
  ~AnsweringRig() {
    stop_ = true;
    thread_.join();
  }
  dds_guid_t guid() const { return participant_.guid(); }
  std::vector<SeenCommand> seen() {
    std::lock_guard lock(mutex_);
    return seen_;
  }

 private:
  void run() {
    while (!stop_) {
      commands_.wait(std::chrono::milliseconds(20));
      for (const auto& r : commands_.take()) {
        if (!r.meta.valid_data) continue;
        SeenCommand c{std::string(dds::view(r.sample->device_id)), std::string(dds::view(r.sample->request_id)),
                      std::string(dds::view(r.sample->client_id)), std::string(dds::view(r.sample->verb)), {}};
        for (uint32_t i = 0; i < r.sample->arguments._length; ++i) {
          const auto& kv = r.sample->arguments._buffer[i];
          c.arguments.emplace_back(dds::view(kv.key), dds::view(kv.value));
        }
        {
          std::lock_guard lock(mutex_);
          seen_.push_back(c);
        }
        if (!answer_ || ignore_first_-- > 0) continue;
        reply(c, "stale-" + c.request_id, "a reply to another request");
        std::string message = c.verb;
        for (const auto& [k, v] : c.arguments) message += " " + k + "=" + v;
        reply(c, c.request_id, message);
      }
    }
  }
  void reply(const SeenCommand& c, const std::string& request_id, const std::string& message) {
    const std::string device = "rig-7";
    const std::string payload = R"({"echo":")" + c.verb + R"("})";
    thermolio_msg_CommandReply r{};
    r.device_id = dds::borrow(device);
    r.request_id = dds::borrow(request_id);
    r.client_id = dds::borrow(c.client_id);
    r.ok = true;
    r.message = dds::borrow(message);
    r.payload_json = dds::borrow(payload);
    replies_.write(r);
  }

  dds::Participant participant_{dds::ParticipantConfig{}};
  dds::Reader<thermolio_msg_Command> commands_{participant_};
  dds::Writer<thermolio_msg_CommandReply> replies_{participant_};
  int ignore_first_;
  bool answer_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<SeenCommand> seen_;
  std::thread thread_;
};

TEST(CommandClient, SendsTheRequestAndReturnsItsOwnReply) {
  dds::Participant client_side{dds::ParticipantConfig{}};
  AnsweringRig rig;
  CommandClient client(client_side, "ctl-test");
  const Reply reply = client.call("rig-7", rig.guid(), "set-param", {{"lio.voxel_size_m", "0.5"}, {"x", "y"}},
                                  Clock::now() + std::chrono::seconds(10));
  EXPECT_EQ(reply.device_id, "rig-7");
  EXPECT_TRUE(reply.ok);
  EXPECT_EQ(reply.message, "set-param lio.voxel_size_m=0.5 x=y") << "the stale reply was taken";
  EXPECT_EQ(reply.payload_json, R"({"echo":"set-param"})");

  const auto seen = rig.seen();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].device_id, "rig-7");
  EXPECT_EQ(seen[0].client_id, "ctl-test");
  EXPECT_EQ(seen[0].request_id.rfind("ctl-test-", 0), 0u) << seen[0].request_id;
  EXPECT_EQ(seen[0].verb, "set-param");
  EXPECT_EQ(seen[0].arguments, (std::vector<std::pair<std::string, std::string>>{{"lio.voxel_size_m", "0.5"},
                                                                                 {"x", "y"}}));
}

TEST(CommandClient, TwoCallsCarryDifferentRequestIds) {
  dds::Participant client_side{dds::ParticipantConfig{}};
  AnsweringRig rig;
  CommandClient client(client_side, "ctl-test");
  EXPECT_EQ(client.call("rig-7", rig.guid(), "status", {}, Clock::now() + std::chrono::seconds(10)).message, "status");
  EXPECT_EQ(client.call("rig-7", rig.guid(), "save", {}, Clock::now() + std::chrono::seconds(10)).message, "save");
  const auto seen = rig.seen();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_NE(seen[0].request_id, seen[1].request_id);
}

TEST(CommandClient, ResendsARequestTheRigDidNotAnswer) {
  dds::Participant client_side{dds::ParticipantConfig{}};
  AnsweringRig rig(/*ignore_first=*/1);
  CommandClient client(client_side, "ctl-test");
  const Reply reply = client.call("rig-7", rig.guid(), "status", {}, Clock::now() + std::chrono::seconds(10));
  EXPECT_EQ(reply.message, "status");
  const auto seen = rig.seen();
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen[0].request_id, seen[1].request_id) << "the resend is the same request";
}

TEST(CommandClient, ARigWithoutCommandEndpointsTimesOut) {
  dds::Participant client_side{dds::ParticipantConfig{}};
  dds::Participant silent{dds::ParticipantConfig{}};  // in the domain, but no command reader or reply writer
  CommandClient client(client_side, "ctl-test");
  const auto start = Clock::now();
  try {
    client.call("rig-9", silent.guid(), "status", {}, start + std::chrono::milliseconds(300));
    FAIL() << "no CommandTimeout";
  } catch (const CommandTimeout& e) {
    EXPECT_NE(std::string(e.what()).find("rig-9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did not match"), std::string::npos) << e.what();
  }
  EXPECT_GE(Clock::now() - start, std::chrono::milliseconds(300));
}

TEST(CommandClient, ARigThatNeverAnswersTimesOutNamingTheVerb) {
  dds::Participant client_side{dds::ParticipantConfig{}};
  AnsweringRig rig(0, /*answer=*/false);
  CommandClient client(client_side, "ctl-test");
  try {
    client.call("rig-7", rig.guid(), "shutdown", {}, Clock::now() + std::chrono::milliseconds(1500));
    FAIL() << "no CommandTimeout";
  } catch (const CommandTimeout& e) {
    EXPECT_NE(std::string(e.what()).find("no reply from rig 'rig-7' to 'shutdown'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(rig.seen().empty()) << "the request never reached the rig";
}

}  // namespace
}  // namespace thermolio::ctl
