// The topic catalogue: complete, consistent with the generated types, and with the QoS of the design
// (DESIGN.md, "Topics"), checked on the dds_qos_t that make_qos() hands to Cyclone.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "common/dds/Message.hpp"
#include "common/dds/Qos.hpp"
#include "common/dds/TopicCatalogue.hpp"

namespace thermolio::dds {
namespace {

using ::testing::HasSubstr;

constexpr int kTopicCount = static_cast<int>(TopicId::RawThermal) + 1;

// What Cyclone will apply, read back from the dds_qos_t.
struct AppliedQos {
  dds_reliability_kind_t reliability{};
  dds_duration_t max_blocking_time = 0;
  dds_durability_kind_t durability{};
  dds_history_kind_t history{};
  int32_t depth = 0;
  bool has_deadline = false;
  dds_duration_t deadline = 0;
  bool has_liveliness = false;
  dds_liveliness_kind_t liveliness{};
  dds_duration_t lease = 0;
};

AppliedQos applied(TopicId id) {
  const QosPtr qos = make_qos(topic_spec(id).qos);
  AppliedQos a;
  EXPECT_TRUE(dds_qget_reliability(qos.get(), &a.reliability, &a.max_blocking_time));
  EXPECT_TRUE(dds_qget_durability(qos.get(), &a.durability));
  EXPECT_TRUE(dds_qget_history(qos.get(), &a.history, &a.depth));
  a.has_deadline = dds_qget_deadline(qos.get(), &a.deadline);
  a.has_liveliness = dds_qget_liveliness(qos.get(), &a.liveliness, &a.lease);
  return a;
}

TEST(TopicCatalogue, EveryTopicIdHasExactlyOneSpec) {
  ASSERT_EQ(topic_catalogue().size(), static_cast<size_t>(kTopicCount));
  for (int i = 0; i < kTopicCount; ++i) {
    const auto id = static_cast<TopicId>(i);
    EXPECT_EQ(topic_spec(id).id, id) << "TopicId " << i;
    int entries = 0;
    for (const auto& spec : topic_catalogue()) entries += spec.id == id;
    EXPECT_EQ(entries, 1) << "TopicId " << i;
  }
}

TEST(TopicCatalogue, AnUncataloguedIdIsALogicError) {
  EXPECT_THROW(topic_spec(static_cast<TopicId>(kTopicCount)), std::logic_error);
}

TEST(TopicCatalogue, NamesAreUniqueAndUnderThermolio) {
  std::set<std::string_view> names, short_names;
  for (const auto& spec : topic_catalogue()) {
    EXPECT_TRUE(names.insert(spec.name).second) << "duplicate name " << spec.name;
    EXPECT_TRUE(short_names.insert(spec.short_name).second) << "duplicate short name " << spec.short_name;
    EXPECT_TRUE(spec.name.starts_with("thermolio/")) << spec.name;
    EXPECT_EQ(spec.name, "thermolio/" + std::string(spec.short_name));
    EXPECT_FALSE(spec.content.empty()) << spec.name;
  }
}

TEST(TopicCatalogue, TypeNamesAreThoseOfTheGeneratedDescriptors) {
  for (const auto& spec : topic_catalogue()) {
    ASSERT_NE(spec.descriptor, nullptr) << spec.name;
    EXPECT_EQ(spec.type_name, std::string_view(spec.descriptor->m_typename)) << spec.name;
    EXPECT_TRUE(spec.type_name.starts_with("thermolio::msg::")) << spec.type_name;
  }
}

template <class T>
void expect_traits_agree_with_catalogue() {
  const TopicSpec& spec = topic_spec(MessageTraits<T>::topic);
  EXPECT_EQ(spec.descriptor, &MessageTraits<T>::descriptor()) << spec.name;
}

TEST(TopicCatalogue, MessageTraitsBindEachTypeToTheTopicOfItsDescriptor) {
  expect_traits_agree_with_catalogue<thermolio_msg_Pose>();
  expect_traits_agree_with_catalogue<thermolio_msg_Cloud>();
  expect_traits_agree_with_catalogue<thermolio_msg_MapTile>();
  expect_traits_agree_with_catalogue<thermolio_msg_ThermalImage>();
  expect_traits_agree_with_catalogue<thermolio_msg_Health>();
  expect_traits_agree_with_catalogue<thermolio_msg_Calibration>();
  expect_traits_agree_with_catalogue<thermolio_msg_Command>();
  expect_traits_agree_with_catalogue<thermolio_msg_CommandReply>();
  expect_traits_agree_with_catalogue<thermolio_msg_Anomaly>();
  expect_traits_agree_with_catalogue<thermolio_msg_RawLidarPacket>();
  expect_traits_agree_with_catalogue<thermolio_msg_RawImu>();
  expect_traits_agree_with_catalogue<thermolio_msg_RawThermalFrame>();
}

TEST(TopicCatalogue, FindTopicByShortOrFullName) {
  for (const auto& spec : topic_catalogue()) {
    EXPECT_EQ(find_topic(spec.short_name), &spec) << spec.short_name;
    EXPECT_EQ(find_topic(spec.name), &spec) << spec.name;
  }
  ASSERT_NE(find_topic("raw/lidar"), nullptr);
  EXPECT_EQ(find_topic("raw/lidar")->id, TopicId::RawLidar);
  EXPECT_EQ(find_topic("thermolio/health")->id, TopicId::Health);
  for (const char* unknown :
       {"", "thermolio/", "Pose", "thermolio/posee", "rt/thermolio/pose", "lidar", " pose"}) {
    EXPECT_EQ(find_topic(unknown), nullptr) << "'" << unknown << "'";
  }
}

TEST(TopicCatalogue, OnlyTheRawTopicsAreRaw) {
  for (const auto& spec : topic_catalogue()) {
    EXPECT_EQ(spec.raw, spec.short_name.starts_with("raw/")) << spec.name;
  }
}

TEST(TopicQos, HealthIsReliableTransientLocalKeepLastOneWithALease) {
  const AppliedQos q = applied(TopicId::Health);
  EXPECT_EQ(q.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(q.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(q.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(q.depth, 1);
  ASSERT_TRUE(q.has_liveliness);
  EXPECT_EQ(q.liveliness, DDS_LIVELINESS_AUTOMATIC);
  // A lease of a few health periods (1 Hz): long enough not to flap, short enough to notice a dead rig.
  EXPECT_EQ(q.lease, DDS_SECS(3));
  EXPECT_EQ(q.max_blocking_time, DDS_MSECS(100));
}

TEST(TopicQos, MapTileIsReliableTransientLocalKeepLastOnePerKey) {
  const AppliedQos q = applied(TopicId::MapTile);
  EXPECT_EQ(q.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(q.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(q.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(q.depth, 1);
  // Keep last 1 is per instance: the key must be the tile's identity, not just the device.
  EXPECT_EQ(thermolio_msg_MapTile_desc.m_nkeys, 5u);  // device_id, session_id, tile_ix, tile_iy, tile_iz
}

TEST(TopicQos, CommandsAreReliableKeepAll) {
  for (const TopicId id : {TopicId::Command, TopicId::CommandReply}) {
    const AppliedQos q = applied(id);
    EXPECT_EQ(q.reliability, DDS_RELIABILITY_RELIABLE) << topic_spec(id).name;
    EXPECT_EQ(q.durability, DDS_DURABILITY_VOLATILE) << topic_spec(id).name;
    EXPECT_EQ(q.history, DDS_HISTORY_KEEP_ALL) << topic_spec(id).name;
  }
}

TEST(TopicQos, LatchedTopicsAreReliableTransientLocal) {
  for (const TopicId id : {TopicId::Calibration, TopicId::Anomaly}) {
    const AppliedQos q = applied(id);
    EXPECT_EQ(q.reliability, DDS_RELIABILITY_RELIABLE) << topic_spec(id).name;
    EXPECT_EQ(q.durability, DDS_DURABILITY_TRANSIENT_LOCAL) << topic_spec(id).name;
  }
}

TEST(TopicQos, StreamsAreBestEffortKeepLast) {
  const AppliedQos pose = applied(TopicId::Pose);
  EXPECT_EQ(pose.reliability, DDS_RELIABILITY_BEST_EFFORT);
  EXPECT_EQ(pose.durability, DDS_DURABILITY_VOLATILE);
  EXPECT_EQ(pose.history, DDS_HISTORY_KEEP_LAST);
  ASSERT_TRUE(pose.has_deadline);
  EXPECT_EQ(pose.deadline, DDS_SECS(1));
  const AppliedQos cloud = applied(TopicId::Cloud);
  EXPECT_EQ(cloud.reliability, DDS_RELIABILITY_BEST_EFFORT);
  EXPECT_EQ(cloud.depth, 2);
  const AppliedQos image = applied(TopicId::ThermalImage);
  EXPECT_EQ(image.reliability, DDS_RELIABILITY_BEST_EFFORT);
  EXPECT_EQ(image.depth, 1);
}

TEST(TopicQos, DescribeSpellsOutTheSpec) {
  EXPECT_EQ(describe(topic_spec(TopicId::Command).qos), "reliable, volatile, keep all");
  EXPECT_EQ(describe(topic_spec(TopicId::Pose).qos), "best effort, volatile, keep last 1, deadline 1 s");
  EXPECT_EQ(describe(topic_spec(TopicId::MapTile).qos), "reliable, transient local, keep last 1");
  const std::string health = describe(topic_spec(TopicId::Health).qos);
  EXPECT_THAT(health, ::testing::StartsWith("reliable, transient local, keep last 1"));
  EXPECT_THAT(health, HasSubstr("liveliness lease 3 s"));
  QosSpec fractional;
  fractional.deadline_s = 0.25;
  EXPECT_EQ(describe(fractional), "best effort, volatile, keep last 1, deadline 0.25 s");
}

TEST(TopicQos, KeepAllIsUnlimited) {
  QosSpec spec;
  spec.history_depth = 0;
  const QosPtr qos = make_qos(spec);
  dds_history_kind_t kind{};
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(qos.get(), &kind, &depth));
  EXPECT_EQ(kind, DDS_HISTORY_KEEP_ALL);
}

}  // namespace
}  // namespace thermolio::dds
