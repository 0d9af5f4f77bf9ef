// Typed Writer -> Reader in one process: every field of Pose and Health (strings, arrays, sequences of
// structs) arrives as written; Owned<T> ownership; who is matched with whom.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "LoopbackDomain.hpp"
#include "common/dds/Matching.hpp"
#include "common/dds/Message.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/Writer.hpp"
#include "common/status/HealthSnapshot.hpp"

namespace thermolio::dds {
namespace {

using testing::eventually;
using testing::take_valid;

// A Health message viewing the strings and vectors of a HealthSnapshot (as the daemon's publisher does).
// Not copyable: `msg` points into the members.
class HealthMessage {
 public:
  explicit HealthMessage(status::HealthSnapshot snapshot) : snapshot_(std::move(snapshot)) {
    for (const auto& s : snapshot_.sensors) {
      sensors_.push_back({borrow(s.name), s.state, borrow(s.detail), s.rate_hz, s.received, s.dropped,
                          s.malformed, s.reconnects, s.sync_offset_s, s.sync_drift_ppm, s.sync_residual_s});
    }
    for (const auto& q : snapshot_.queues)
      queues_.push_back({borrow(q.name), q.depth, q.capacity, q.dropped});
    msg_.device_id = borrow(snapshot_.device_id);
    msg_.stamp_ns = snapshot_.stamp_ns;
    msg_.site = borrow(snapshot_.site);
    msg_.software_version = borrow(snapshot_.software_version);
    msg_.config_hash = borrow(snapshot_.config_hash);
    msg_.state = borrow(snapshot_.state);
    msg_.uptime_s = snapshot_.uptime_s;
    msg_.cpu_percent = snapshot_.cpu_percent;
    msg_.rss_bytes = snapshot_.rss_bytes;
    msg_.disk_free_bytes = snapshot_.disk_free_bytes;
    msg_.sensors = borrow_sequence<dds_sequence_thermolio_msg_SensorHealth>(std::span(sensors_));
    msg_.queues = borrow_sequence<dds_sequence_thermolio_msg_QueueHealth>(std::span(queues_));
    msg_.lio_status = snapshot_.lio_status;
  }
  HealthMessage(const HealthMessage&) = delete;
  HealthMessage& operator=(const HealthMessage&) = delete;

  const thermolio_msg_Health& msg() const { return msg_; }
  const status::HealthSnapshot& snapshot() const { return snapshot_; }

 private:
  status::HealthSnapshot snapshot_;
  std::vector<thermolio_msg_SensorHealth> sensors_;
  std::vector<thermolio_msg_QueueHealth> queues_;
  thermolio_msg_Health msg_{};
};

status::HealthSnapshot sample_health() {
  status::HealthSnapshot h;
  h.device_id = "rig-01";
  h.stamp_ns = 1'765'000'000'123'456'789;
  h.site = "bridge-north";
  h.software_version = "0.1.0+test";
  h.config_hash = std::string(64, 'f');
  h.state = "running";
  h.uptime_s = 3600.25;
  h.cpu_percent = 87.5;
  h.rss_bytes = 123'456'789'012ull;
  h.disk_free_bytes = 9'876'543'210'987ull;
  h.sensors = {
      {"lidar", thermolio_msg_SENSOR_STREAMING, "Mid-70 at 192.168.1.3", 10.0, 36000, 2, 7, 1, 1e-4, 12.5, 2e-6},
      {"imu", thermolio_msg_SENSOR_LOST, "", 0.0, 720000, 0, 0, 3, -3.5e-3, -0.25, 0.0},
      {"thermal", thermolio_msg_SENSOR_ERROR, std::string(300, 'x'), 30.0, 108000, 17, 99, 0, 0.0125, 0, 1e-5}};
  h.queues = {{"lio", 3, 16, 0}, {"fusion", 16, 16, 12345678901ull}};
  h.lio_status = thermolio_msg_LIO_DEGENERATE;
  return h;
}

// A pose with every member set to a distinct value.
struct PoseMessage {
  std::string device_id = "rig-pose";
  std::string frame_id = "map";
  thermolio_msg_Pose msg{};
  PoseMessage() {
    msg.device_id = borrow(device_id);
    msg.frame_id = borrow(frame_id);
    msg.stamp_ns = -1'234'567'890'123;  // before the epoch: the sign must survive
    msg.sequence_number = 0xFEDCBA9876543210ull;
    msg.position_m = {1.5, -2.25, 1e6};
    msg.orientation = {0.5, -0.5, 0.5, -0.5};
    msg.velocity_m_s = {0.125, 1e-9, -42.0};
    for (int i = 0; i < 36; ++i) msg.covariance[i] = (i % 7 == 0 ? 1.0 : 1e-3) * (i + 1);
    msg.status = thermolio_msg_LIO_TRACKING;
    msg.stationary = true;
  }
  PoseMessage(const PoseMessage&) = delete;
};

class PubSub : public ::testing::Test {
 protected:
  Participant publisher_side_{ParticipantConfig{}};
  Participant subscriber_side_{ParticipantConfig{}};
};

TEST_F(PubSub, PoseRoundTripsEveryField) {
  Writer<thermolio_msg_Pose> writer(publisher_side_);
  Reader<thermolio_msg_Pose> reader(subscriber_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const PoseMessage in;
  writer.write(in.msg, 1'700'000'000'000'000'000);
  const auto got = take_valid(reader, 1);
  ASSERT_EQ(got.size(), 1u);
  const thermolio_msg_Pose& out = *got[0].sample;
  EXPECT_EQ(view(out.device_id), "rig-pose");
  EXPECT_EQ(view(out.frame_id), "map");
  EXPECT_EQ(out.stamp_ns, in.msg.stamp_ns);
  EXPECT_EQ(out.sequence_number, in.msg.sequence_number);
  EXPECT_EQ(out.position_m.x, 1.5);
  EXPECT_EQ(out.position_m.y, -2.25);
  EXPECT_EQ(out.position_m.z, 1e6);
  EXPECT_EQ(out.orientation.w, 0.5);
  EXPECT_EQ(out.orientation.x, -0.5);
  EXPECT_EQ(out.orientation.y, 0.5);
  EXPECT_EQ(out.orientation.z, -0.5);
  EXPECT_EQ(out.velocity_m_s.x, 0.125);
  EXPECT_EQ(out.velocity_m_s.y, 1e-9);
  EXPECT_EQ(out.velocity_m_s.z, -42.0);
  for (int i = 0; i < 36; ++i)
    EXPECT_EQ(out.covariance[i], in.msg.covariance[i]) << "covariance[" << i << "]";
  EXPECT_EQ(out.status, thermolio_msg_LIO_TRACKING);
  EXPECT_TRUE(out.stationary);
  // The source time stamp given to write() is the one the reader sees.
  EXPECT_EQ(got[0].meta.source_time_ns, 1'700'000'000'000'000'000);
  EXPECT_TRUE(got[0].meta.valid_data);
  EXPECT_EQ(got[0].meta.instance_state, DDS_IST_ALIVE);
}

TEST_F(PubSub, HealthRoundTripsStringsAndSequences) {
  Writer<thermolio_msg_Health> writer(publisher_side_);
  Reader<thermolio_msg_Health> reader(subscriber_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const HealthMessage in(sample_health());
  writer.write(in.msg());
  const auto got = take_valid(reader, 1);
  ASSERT_EQ(got.size(), 1u);
  const status::HealthSnapshot out = status::from_message(*got[0].sample);
  // Field by field against the snapshot that was written, then as a whole through to_json.
  const status::HealthSnapshot& h = in.snapshot();
  EXPECT_EQ(out.device_id, h.device_id);
  EXPECT_EQ(out.stamp_ns, h.stamp_ns);
  EXPECT_EQ(out.site, h.site);
  EXPECT_EQ(out.config_hash, h.config_hash);
  EXPECT_EQ(out.rss_bytes, h.rss_bytes);
  EXPECT_EQ(out.disk_free_bytes, h.disk_free_bytes);
  ASSERT_EQ(out.sensors.size(), 3u);
  EXPECT_EQ(out.sensors[0].name, "lidar");
  EXPECT_EQ(out.sensors[0].detail, "Mid-70 at 192.168.1.3");
  EXPECT_EQ(out.sensors[1].state, thermolio_msg_SENSOR_LOST);
  EXPECT_EQ(out.sensors[1].reconnects, 3u);
  EXPECT_EQ(out.sensors[1].sync_drift_ppm, -0.25);
  EXPECT_EQ(out.sensors[1].detail, "");
  EXPECT_EQ(out.sensors[1].sync_offset_s, -3.5e-3);
  EXPECT_EQ(out.sensors[2].detail, std::string(300, 'x'));
  EXPECT_EQ(out.sensors[2].dropped, 17u);
  EXPECT_EQ(out.sensors[2].malformed, 99u);
  ASSERT_EQ(out.queues.size(), 2u);
  EXPECT_EQ(out.queues[1].name, "fusion");
  EXPECT_EQ(out.queues[1].dropped, 12345678901ull);
  EXPECT_EQ(out.lio_status, thermolio_msg_LIO_DEGENERATE);
  EXPECT_EQ(status::to_json(out), status::to_json(h));
}

TEST_F(PubSub, EmptySequencesAndStringsRoundTrip) {
  Writer<thermolio_msg_Health> writer(publisher_side_);
  Reader<thermolio_msg_Health> reader(subscriber_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  status::HealthSnapshot h;
  h.device_id = "bare";
  const HealthMessage in(h);
  writer.write(in.msg());
  const auto got = take_valid(reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(elements(got[0].sample->sensors).empty());
  EXPECT_TRUE(elements(got[0].sample->queues).empty());
  EXPECT_EQ(status::to_json(status::from_message(*got[0].sample)), status::to_json(h));
}

TEST_F(PubSub, OwnedSamplesMoveTheirContents) {
  Writer<thermolio_msg_Pose> writer(publisher_side_);
  Reader<thermolio_msg_Pose> reader(subscriber_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  PoseMessage first, second;
  second.device_id = "rig-second";
  second.msg.device_id = borrow(second.device_id);
  writer.write(first.msg);
  writer.write(second.msg);
  auto got = take_valid(reader, 2);
  ASSERT_EQ(got.size(), 2u);

  Owned<thermolio_msg_Pose> a(std::move(got[0].sample));
  EXPECT_EQ(got[0].sample->device_id, nullptr);  // the moved-from owner holds nothing to free twice
  EXPECT_EQ(got[0].sample->frame_id, nullptr);
  EXPECT_EQ(view(got[0].sample->device_id), "");
  EXPECT_EQ(view(a->device_id), "rig-pose");

  Owned<thermolio_msg_Pose> b = std::move(got[1].sample);
  EXPECT_EQ(view(b->device_id), "rig-second");
  b = std::move(a);  // b's previous contents are released, a's are taken over
  EXPECT_EQ(view(b->device_id), "rig-pose");
  EXPECT_EQ(view(b->frame_id), "map");
  EXPECT_EQ(a->device_id, nullptr);

  Owned<thermolio_msg_Pose>& alias = b;
  b = std::move(alias);  // self-move keeps the value
  EXPECT_EQ(view(b->device_id), "rig-pose");
}

TEST(Owned, FreesWhatCycloneAllocated) {
  // Contents allocated the way Cyclone allocates them; the leak checker of a sanitizer build verifies the
  // release, here the pointers must at least be gone after destruction of a moved-into owner.
  thermolio_msg_Command filled{};
  filled.device_id = dds_string_dup("rig");
  filled.verb = dds_string_dup("status");
  filled.arguments._buffer =
      static_cast<thermolio_msg_KeyValue*>(dds_alloc(2 * sizeof(thermolio_msg_KeyValue)));
  filled.arguments._maximum = filled.arguments._length = 2;
  filled.arguments._release = true;
  for (uint32_t i = 0; i < 2; ++i) {
    filled.arguments._buffer[i].key = dds_string_dup("k");
    filled.arguments._buffer[i].value = dds_string_dup("v");
  }
  Owned<thermolio_msg_Command> owner(filled);
  EXPECT_EQ(view(owner->verb), "status");
  ASSERT_EQ(elements(owner->arguments).size(), 2u);
  EXPECT_EQ(view(elements(owner->arguments)[1].value), "v");
  Owned<thermolio_msg_Command> empty;
  EXPECT_EQ(empty->device_id, nullptr);
  EXPECT_TRUE(elements(empty->arguments).empty());
  empty = std::move(owner);
  EXPECT_EQ(view(empty->device_id), "rig");
}

TEST_F(PubSub, MatchedParticipantsNameTheOtherSide) {
  Writer<thermolio_msg_Pose> writer(publisher_side_);
  Reader<thermolio_msg_Pose> reader(subscriber_side_);
  ASSERT_TRUE(eventually([&] { return !writer.matched_participants().empty(); }));
  const std::vector<dds_guid_t> readers_side = writer.matched_participants();
  EXPECT_EQ(readers_side.size(), 1u);
  EXPECT_TRUE(contains(readers_side, subscriber_side_.guid()))
      << "matched " << to_string(readers_side[0]) << ", reader participant "
      << to_string(subscriber_side_.guid());
  EXPECT_FALSE(contains(readers_side, publisher_side_.guid()));

  ASSERT_TRUE(eventually([&] { return !reader.matched_participants().empty(); }));
  EXPECT_TRUE(contains(reader.matched_participants(), publisher_side_.guid()));
  EXPECT_EQ(reader.matched_writers(), 1u);

  const PoseMessage pose;
  writer.write(pose.msg);
  const auto got = take_valid(reader, 1);
  ASSERT_EQ(got.size(), 1u);
  const auto from = reader.participant_of(got[0].meta);
  ASSERT_TRUE(from.has_value());
  EXPECT_TRUE(same_guid(*from, publisher_side_.guid()));
}

TEST_F(PubSub, MatchedParticipantsCountEachParticipantOnce) {
  Writer<thermolio_msg_Pose> writer(publisher_side_);
  Reader<thermolio_msg_Pose> reader1(subscriber_side_);
  Reader<thermolio_msg_Pose> reader2(subscriber_side_);
  Participant third({});
  Reader<thermolio_msg_Pose> reader3(third);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 3; }));
  const auto guids = writer.matched_participants();
  EXPECT_EQ(guids.size(), 2u);
  EXPECT_TRUE(contains(guids, subscriber_side_.guid()));
  EXPECT_TRUE(contains(guids, third.guid()));
}

TEST_F(PubSub, ParticipantOfAnUnknownPublicationIsEmpty) {
  Reader<thermolio_msg_Pose> reader(subscriber_side_);
  SampleMeta meta;
  meta.publication = 0x1234567890ull;
  EXPECT_FALSE(reader.participant_of(meta).has_value());
}

TEST_F(PubSub, WaitTimesOutWithoutDataAndReturnsWhenDataArrives) {
  Writer<thermolio_msg_Pose> writer(publisher_side_);
  Reader<thermolio_msg_Pose> reader(subscriber_side_);
  EXPECT_FALSE(reader.wait(std::chrono::milliseconds(20)));
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const PoseMessage pose;
  writer.write(pose.msg);
  EXPECT_TRUE(reader.wait(std::chrono::seconds(10)));
  EXPECT_EQ(reader.take().size(), 1u);
  EXPECT_TRUE(reader.take().empty());
}

TEST_F(PubSub, DataAvailableListenerIsCalled) {
  Writer<thermolio_msg_Pose> writer(publisher_side_);
  Reader<thermolio_msg_Pose> reader(subscriber_side_);
  std::mutex mutex;
  std::condition_variable arrived;
  int calls = 0;
  reader.on_data_available([&] {
    std::lock_guard lock(mutex);
    ++calls;
    arrived.notify_all();
  });
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const PoseMessage pose;
  writer.write(pose.msg);
  std::unique_lock lock(mutex);
  EXPECT_TRUE(arrived.wait_for(lock, std::chrono::seconds(10), [&] { return calls > 0; }));
  lock.unlock();
  const auto got = reader.take();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(view(got[0].sample->device_id), "rig-pose");
}

// Flags of the listener below: globals, so that the callback touches nothing of its own but `canary`.
std::atomic<bool> g_listener_entered{false};
std::atomic<bool> g_listener_release{false};
std::atomic<bool> g_listener_canary_intact{true};

TEST_F(PubSub, ReplacingTheListenerWhileItRunsLeavesTheRunningCallbackIntact) {
  Writer<thermolio_msg_Pose> writer(publisher_side_);
  Reader<thermolio_msg_Pose> reader(subscriber_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  constexpr uint64_t kCanary = 0x5EED5EED5EED5EEDull;
  std::array<uint64_t, 16> canary;
  canary.fill(kCanary);
  // The callback checks its own state after it was made to wait: if the std::function it runs in was
  // destroyed meanwhile, the state is freed memory (a sanitizer build reports the use after free).
  reader.on_data_available([canary] {
    g_listener_entered = true;
    while (!g_listener_release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    for (const uint64_t word : canary) {
      if (word != kCanary) g_listener_canary_intact = false;
    }
  });
  const PoseMessage pose;
  std::thread write_thread([&] { writer.write(pose.msg); });
  ASSERT_TRUE(eventually([] { return g_listener_entered.load(); }));
  std::thread releaser([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    g_listener_release = true;
  });
  reader.on_data_available([] {});  // while the first callback is still running
  releaser.join();
  write_thread.join();
  EXPECT_TRUE(g_listener_canary_intact) << "the running callback's state was freed under it";
}

TEST_F(PubSub, DisposeReachesTheReaderAsAnInstanceStateChange) {
  Writer<thermolio_msg_Health> writer(publisher_side_);
  Reader<thermolio_msg_Health> reader(subscriber_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  status::HealthSnapshot h;
  h.device_id = "gone";
  const HealthMessage in(h);
  writer.write(in.msg());
  ASSERT_EQ(take_valid(reader, 1).size(), 1u);
  writer.dispose(in.msg());
  std::vector<Received<thermolio_msg_Health>> changes;
  ASSERT_TRUE(eventually([&] {
    for (auto& r : reader.take()) changes.push_back(std::move(r));
    return !changes.empty();
  }));
  EXPECT_FALSE(changes[0].meta.valid_data);
  EXPECT_EQ(changes[0].meta.instance_state, DDS_IST_NOT_ALIVE_DISPOSED);
  EXPECT_EQ(view(changes[0].sample->device_id), "gone");  // the key of the disposed instance
}

}  // namespace
}  // namespace thermolio::dds
