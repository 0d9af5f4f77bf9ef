// WaitSet: woken from another thread (shutdown), and returning the tokens of attached read conditions.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "LoopbackDomain.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/WaitSet.hpp"
#include "common/dds/Writer.hpp"

namespace thermolio::dds {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using std::chrono::steady_clock;
using testing::eventually;

TEST(WaitSet, TimesOutWithNothingTriggered) {
  Participant participant({});
  WaitSet waitset(participant);
  const auto start = steady_clock::now();
  EXPECT_TRUE(waitset.wait(milliseconds(50)).empty());
  EXPECT_GE(steady_clock::now() - start, milliseconds(40));
}

TEST(WaitSet, WakeFromAnotherThreadReturnsTheWakeToken) {
  Participant participant({});
  WaitSet waitset(participant);
  const auto start = steady_clock::now();
  std::thread waker([&] {
    std::this_thread::sleep_for(milliseconds(100));
    waitset.wake();
  });
  const std::vector<dds_attach_t> tokens = waitset.wait(seconds(30));
  const auto waited = steady_clock::now() - start;
  waker.join();
  EXPECT_EQ(tokens, std::vector<dds_attach_t>{WaitSet::kWake});
  // Woken by wake(), not by the timeout, and not before wake() was called.
  EXPECT_LT(waited, seconds(20));
  EXPECT_GE(waited, milliseconds(90));
}

TEST(WaitSet, WakeBeforeWaitIsKeptUntilReset) {
  Participant participant({});
  WaitSet waitset(participant);
  waitset.wake();
  EXPECT_EQ(waitset.wait(seconds(10)), std::vector<dds_attach_t>{WaitSet::kWake});
  EXPECT_EQ(waitset.wait(seconds(10)), std::vector<dds_attach_t>{WaitSet::kWake});
  waitset.reset_wake();
  EXPECT_TRUE(waitset.wait(milliseconds(20)).empty());
}

TEST(WaitSet, AttachedReadConditionsReturnTheirTokens) {
  Participant participant({});
  Writer<thermolio_msg_Pose> pose_writer(participant);
  Writer<thermolio_msg_Health> health_writer(participant);
  Reader<thermolio_msg_Pose> pose_reader(participant);
  Reader<thermolio_msg_Health> health_reader(participant);
  WaitSet waitset(participant);
  waitset.attach(pose_reader.read_condition(), 11);
  waitset.attach(health_reader.read_condition(), 22);
  ASSERT_TRUE(
      eventually([&] { return health_writer.matched_readers() == 1 && pose_writer.matched_readers() == 1; }));

  const std::string device = "ws";
  thermolio_msg_Health health{};
  health.device_id = borrow(device);
  health_writer.write(health);
  EXPECT_EQ(waitset.wait(seconds(10)), std::vector<dds_attach_t>{22});
  ASSERT_EQ(health_reader.take().size(), 1u);
  EXPECT_TRUE(waitset.wait(milliseconds(20)).empty());  // taken: the condition no longer holds

  thermolio_msg_Pose pose{};
  pose.device_id = borrow(device);
  pose_writer.write(pose);
  health_writer.write(health);
  ASSERT_TRUE(eventually([&] { return waitset.wait(milliseconds(10)).size() == 2; }));
  std::vector<dds_attach_t> both = waitset.wait(seconds(1));
  std::sort(both.begin(), both.end());
  EXPECT_EQ(both, (std::vector<dds_attach_t>{11, 22}));
  waitset.wake();
  both = waitset.wait(seconds(1));
  std::sort(both.begin(), both.end());
  EXPECT_EQ(both, (std::vector<dds_attach_t>{WaitSet::kWake, 11, 22}));
}

}  // namespace
}  // namespace thermolio::dds
