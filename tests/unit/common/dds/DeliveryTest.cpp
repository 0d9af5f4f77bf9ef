// Delivery guarantees that follow from the catalogue's QoS: transient-local Health for late joiners,
// reliable keep-all commands, and partitions separating sites.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <thread>
#include <vector>

#include "HealthSample.hpp"
#include "LoopbackDomain.hpp"
#include "common/dds/Message.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/Writer.hpp"

namespace thermolio::dds {
namespace {

using testing::eventually;
using testing::take_valid;

using testing::health;

ParticipantConfig in_partition(std::string partition) {
  ParticipantConfig config;
  config.partitions = {std::move(partition)};
  return config;
}

// Device id -> stamps received, in arrival order.
std::map<std::string, std::vector<int64_t>> by_device(
    const std::vector<Received<thermolio_msg_Health>>& samples) {
  std::map<std::string, std::vector<int64_t>> out;
  for (const auto& s : samples) out[std::string(view(s.sample->device_id))].push_back(s.sample->stamp_ns);
  return out;
}

TEST(Delivery, LateJoinerGetsTheLastHealthOfEveryRig) {
  Participant rig({});
  Writer<thermolio_msg_Health> writer(rig);
  const std::string a = "rig-a", b = "rig-b";
  for (int64_t stamp = 1; stamp <= 5; ++stamp) writer.write(health(a, stamp));
  writer.write(health(b, 100));
  writer.write(health(b, 101));

  Participant client({});
  Reader<thermolio_msg_Health> reader(client);  // joins after everything was written
  auto got = take_valid(reader, 2);
  // Anything beyond the last sample per instance would arrive together with it; give it a moment anyway.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (auto& r : reader.take()) {
    if (r.meta.valid_data) got.push_back(std::move(r));
  }
  const auto received = by_device(got);
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received.at(a), std::vector<int64_t>{5});
  EXPECT_EQ(received.at(b), std::vector<int64_t>{101});
}

TEST(Delivery, FiveHundredCommandsArriveCompleteAndInOrder) {
  Participant client({});
  Participant rig({});
  Reader<thermolio_msg_Command> reader(rig);
  Writer<thermolio_msg_Command> writer(client);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));

  constexpr int kCommands = 500;
  const std::string device = "rig-1", client_id = "ctl-test", verb = "set-param";
  for (int i = 0; i < kCommands; ++i) {
    const std::string request_id = "ctl-test-" + std::to_string(i);
    const std::string key = "health.period_s", value = std::to_string(i);
    std::vector<thermolio_msg_KeyValue> args{{borrow(key), borrow(value)}};
    thermolio_msg_Command cmd{};
    cmd.device_id = borrow(device);
    cmd.request_id = borrow(request_id);
    cmd.client_id = borrow(client_id);
    cmd.stamp_ns = i;
    cmd.verb = borrow(verb);
    cmd.arguments = borrow_sequence<dds_sequence_thermolio_msg_KeyValue>(std::span(args));
    writer.write(cmd);
  }
  // The reader is not taking while the commands are written: keep-all must hold every one of them.
  const auto got = take_valid(reader, kCommands, std::chrono::seconds(30));
  ASSERT_EQ(got.size(), static_cast<size_t>(kCommands));
  for (int i = 0; i < kCommands; ++i) {
    const thermolio_msg_Command& cmd = *got[static_cast<size_t>(i)].sample;
    ASSERT_EQ(view(cmd.request_id), "ctl-test-" + std::to_string(i)) << "position " << i;
    EXPECT_EQ(cmd.stamp_ns, i);
    ASSERT_EQ(elements(cmd.arguments).size(), 1u);
    EXPECT_EQ(view(elements(cmd.arguments)[0].value), std::to_string(i));
  }
  EXPECT_TRUE(reader.take().empty());
}

TEST(Delivery, PartitionsSeparateSitesAndAWildcardSeesAll) {
  Participant site_a(in_partition("siteA"));
  Participant site_b(in_partition("siteB"));
  Participant watcher_a(in_partition("siteA"));
  Participant fleet(in_partition("*"));
  Writer<thermolio_msg_Health> writer_a(site_a);
  Writer<thermolio_msg_Health> writer_b(site_b);
  Reader<thermolio_msg_Health> reader_a(watcher_a);
  Reader<thermolio_msg_Health> reader_all(fleet);

  ASSERT_TRUE(eventually([&] { return writer_a.matched_readers() == 2 && writer_b.matched_readers() == 1; }));
  const std::string a = "rig-in-a", b = "rig-in-b";
  writer_a.write(health(a, 1));
  writer_b.write(health(b, 2));

  const auto all = by_device(take_valid(reader_all, 2));
  EXPECT_EQ(all.size(), 2u);
  EXPECT_TRUE(all.count(a));
  EXPECT_TRUE(all.count(b));

  auto only_a = take_valid(reader_a, 1);
  // rig-in-b was delivered to the wildcard reader already; had it been meant for siteA it would be here too.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (auto& r : reader_a.take()) {
    if (r.meta.valid_data) only_a.push_back(std::move(r));
  }
  const auto seen_by_a = by_device(only_a);
  EXPECT_EQ(seen_by_a.size(), 1u);
  EXPECT_TRUE(seen_by_a.count(a));
  EXPECT_FALSE(seen_by_a.count(b)) << "a siteA reader received a siteB sample";
  EXPECT_EQ(writer_b.matched_readers(), 1u);
}

}  // namespace
}  // namespace thermolio::dds
