// FleetDirectory against the Health samples of stand-in rigs (plain DDS writers on participants of their
// own): a rig is found with what it published and the GUID of the participant that published it; a rig that
// says "stopping" or whose writer is gone is no longer alive; one nobody publishes is not found in time.
#include "clients/ctl/FleetDirectory.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "common/dds/Matching.hpp"
#include "common/dds/Writer.hpp"
#include "tests/unit/common/dds/LoopbackDomain.hpp"

namespace thermolio::ctl {
namespace {

using dds::testing::eventually;
using Clock = std::chrono::steady_clock;

thermolio_msg_Health health(const std::string& device, const std::string& state, const std::string& site,
                            int64_t stamp_ns) {
  thermolio_msg_Health msg{};
  msg.device_id = dds::borrow(device);
  msg.state = dds::borrow(state);
  msg.site = dds::borrow(site);
  msg.stamp_ns = stamp_ns;
  return msg;
}

// A rig as the directory sees one: a participant of its own publishing Health.
struct HealthPublishingRig {
  dds::Participant participant{dds::ParticipantConfig{}};
  std::unique_ptr<dds::Writer<thermolio_msg_Health>> writer =
      std::make_unique<dds::Writer<thermolio_msg_Health>>(participant);
  void publish(const std::string& device, const std::string& state, const std::string& site, int64_t stamp_ns) {
    const auto msg = health(device, state, site, stamp_ns);
    writer->write(msg);
  }
};

TEST(FleetDirectory, FindsEachRigWithItsHealthAndParticipant) {
  dds::Participant client{dds::ParticipantConfig{}};
  HealthPublishingRig a, b;
  a.publish("rig-a", "running", "north", 11);
  b.publish("rig-b", "idle", "south", 22);
  FleetDirectory fleet(client);  // joins late: Health is transient local, the latest sample still arrives
  ASSERT_TRUE(fleet.wait_for("rig-a", Clock::now() + std::chrono::seconds(10)));
  ASSERT_TRUE(fleet.wait_for("rig-b", Clock::now() + std::chrono::seconds(10)));

  const RigEntry* ra = fleet.find("rig-a");
  const RigEntry* rb = fleet.find("rig-b");
  ASSERT_NE(ra, nullptr);
  ASSERT_NE(rb, nullptr);
  EXPECT_EQ(ra->health.device_id, "rig-a");
  EXPECT_EQ(ra->health.state, "running");
  EXPECT_EQ(ra->health.site, "north");
  EXPECT_EQ(ra->health.stamp_ns, 11);
  EXPECT_EQ(rb->health.state, "idle");
  EXPECT_EQ(rb->health.site, "south");
  // The GUID the command client will wait for must be the publishing participant's, not another's.
  EXPECT_TRUE(dds::same_guid(ra->participant, a.participant.guid()));
  EXPECT_TRUE(dds::same_guid(rb->participant, b.participant.guid()));
  EXPECT_FALSE(dds::same_guid(ra->participant, rb->participant));
  EXPECT_EQ(fleet.alive().size(), 2u);
  EXPECT_EQ(fleet.find("rig-c"), nullptr);
}

TEST(FleetDirectory, ARigNobodyPublishesIsNotFoundBeforeTheDeadline) {
  dds::Participant client{dds::ParticipantConfig{}};
  HealthPublishingRig a;
  a.publish("rig-a", "running", "", 1);
  FleetDirectory fleet(client);
  const auto start = Clock::now();
  EXPECT_FALSE(fleet.wait_for("rig-z", start + std::chrono::milliseconds(300)));
  EXPECT_GE(Clock::now() - start, std::chrono::milliseconds(300)) << "gave up before the deadline";
  EXPECT_EQ(fleet.find("rig-z"), nullptr);
}

TEST(FleetDirectory, ARigThatStopsOrLosesItsWriterIsNoLongerAlive) {
  dds::Participant client{dds::ParticipantConfig{}};
  HealthPublishingRig a, b;
  a.publish("rig-a", "running", "", 1);
  b.publish("rig-b", "running", "", 1);
  FleetDirectory fleet(client);
  ASSERT_TRUE(fleet.wait_for("rig-a", Clock::now() + std::chrono::seconds(10)));
  ASSERT_TRUE(fleet.wait_for("rig-b", Clock::now() + std::chrono::seconds(10)));

  a.publish("rig-a", "stopping", "", 2);
  b.writer.reset();  // the rig's writer goes away: its instance is no longer alive
  ASSERT_TRUE(eventually([&] {
    fleet.update();
    return !fleet.find("rig-a")->alive && !fleet.find("rig-b")->alive;
  })) << "rig-a alive " << fleet.find("rig-a")->alive << ", rig-b alive " << fleet.find("rig-b")->alive;
  EXPECT_EQ(fleet.find("rig-a")->health.state, "stopping");
  EXPECT_TRUE(fleet.alive().empty());
}

TEST(FleetDirectory, WaitForAnyCollectsTheRigsHeardWithinTheSettleTime) {
  dds::Participant client{dds::ParticipantConfig{}};
  HealthPublishingRig a, b;
  a.publish("rig-a", "running", "", 1);
  b.publish("rig-b", "running", "", 1);
  FleetDirectory fleet(client);
  fleet.wait_for_any(Clock::now() + std::chrono::seconds(10), std::chrono::seconds(2));
  EXPECT_EQ(fleet.alive().size(), 2u);
}

}  // namespace
}  // namespace thermolio::ctl
