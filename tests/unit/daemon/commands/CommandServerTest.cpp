// CommandServer over real DDS on a private loopback domain: addressing, replies carrying the request id,
// and the reply cache that answers a resent request without running the command twice.
#include "daemon/commands/CommandServer.hpp"

#include <gtest/gtest.h>

#include "tests/unit/common/dds/LoopbackDomain.hpp"

namespace thermolio::daemon {
namespace {

using dds::testing::eventually;
using dds::testing::take_valid;

class CommandServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dispatcher_.add("count", {}, "count", [this](const CommandRequest&) {
      ++calls_;
      return CommandResult::success("counted " + std::to_string(calls_));
    });
  }
  void send(const std::string& device, const std::string& request_id, const std::string& verb) {
    const std::string client = "test-client";
    thermolio_msg_Command cmd{};
    cmd.device_id = dds::borrow(device);
    cmd.request_id = dds::borrow(request_id);
    cmd.client_id = dds::borrow(client);
    cmd.verb = dds::borrow(verb);
    commands_.write(cmd);
  }
  // Polls the server until `n` replies arrived at the client.
  std::vector<dds::Received<thermolio_msg_CommandReply>> serve_until(size_t n) {
    std::vector<dds::Received<thermolio_msg_CommandReply>> out;
    eventually([&] {
      server_.poll();
      for (auto& r : replies_.take()) {
        if (r.meta.valid_data) out.push_back(std::move(r));
      }
      return out.size() >= n;
    });
    return out;
  }

  dds::Participant daemon_side_{dds::ParticipantConfig{}};
  dds::Participant client_side_{dds::ParticipantConfig{}};
  CommandDispatcher dispatcher_;
  int calls_ = 0;
  CommandServer server_{daemon_side_, "rig-1", dispatcher_};
  dds::Writer<thermolio_msg_Command> commands_{client_side_};
  dds::Reader<thermolio_msg_CommandReply> replies_{client_side_};
};

TEST_F(CommandServerTest, RepliesCarryTheRequestIdAndDeviceAndIgnoreOtherRigs) {
  ASSERT_TRUE(eventually([&] { return commands_.matched_readers() == 1 && replies_.matched_writers() == 1; }));
  send("rig-2", "r-other", "count");
  send("rig-1", "r-1", "count");
  send("*", "r-all", "count");
  const auto replies = serve_until(2);
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(dds::view(replies[0].sample->request_id), "r-1");
  EXPECT_EQ(dds::view(replies[1].sample->request_id), "r-all");
  for (const auto& r : replies) {
    EXPECT_EQ(dds::view(r.sample->device_id), "rig-1");
    EXPECT_TRUE(r.sample->ok);
  }
  EXPECT_EQ(calls_, 2);
  EXPECT_EQ(server_.stats().ignored, 1u);
}

TEST_F(CommandServerTest, AResentRequestIsAnsweredAgainWithoutRunningTwice) {
  ASSERT_TRUE(eventually([&] { return commands_.matched_readers() == 1 && replies_.matched_writers() == 1; }));
  send("rig-1", "r-7", "count");
  send("rig-1", "r-7", "count");
  const auto replies = serve_until(2);
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(calls_, 1) << "the resent request ran the handler again";
  EXPECT_EQ(dds::view(replies[0].sample->message), "counted 1");
  EXPECT_EQ(dds::view(replies[1].sample->message), "counted 1");
  EXPECT_EQ(server_.stats().duplicates, 1u);
}

TEST_F(CommandServerTest, UnknownVerbAndMissingRequestId) {
  ASSERT_TRUE(eventually([&] { return commands_.matched_readers() == 1 && replies_.matched_writers() == 1; }));
  send("rig-1", "", "count");        // no request id: dropped, nobody could match a reply
  send("rig-1", "r-9", "explode");   // unknown verb: an error reply
  const auto replies = serve_until(1);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_FALSE(replies[0].sample->ok);
  EXPECT_NE(std::string(dds::view(replies[0].sample->message)).find("unknown verb 'explode'"), std::string::npos);
  EXPECT_EQ(server_.stats().rejected, 2u);
  EXPECT_EQ(calls_, 0);
}

}  // namespace
}  // namespace thermolio::daemon
