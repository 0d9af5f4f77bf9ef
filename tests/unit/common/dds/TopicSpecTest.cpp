// Topics given by a TopicSpec rather than by a catalogue type: a type of the tests' own (TestSample.idl)
// on topics outside the catalogue, a spec whose type is not the endpoint's, topics told apart by name
// rather than by TopicId, and Reader::take_reusing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "LoopbackDomain.hpp"
#include "TestSample.h"
#include "common/dds/Message.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/Writer.hpp"

namespace thermolio::dds {
// Echo is a Sample (it has a descriptor) and no Message (it has no catalogue topic).
template <>
struct MessageTraits<thermolio_test_Echo> {
  static const dds_topic_descriptor_t& descriptor() { return thermolio_test_Echo_desc; }
};

namespace {

using testing::eventually;
using ::testing::HasSubstr;
using testing::take_valid;
using Echo = thermolio_test_Echo;

static_assert(Sample<Echo> && !Message<Echo>);
static_assert(Message<thermolio_msg_Pose>);
// Without a catalogue topic there is nothing for the one-argument constructors to find.
static_assert(!std::is_constructible_v<Writer<Echo>, Participant&>);
static_assert(!std::is_constructible_v<Reader<Echo>, Participant&>);
static_assert(std::is_constructible_v<Writer<Echo>, Participant&, const TopicSpec&>);
// Endpoints keep a pointer to their spec: a temporary one would dangle.
static_assert(!std::is_constructible_v<Writer<Echo>, Participant&, TopicSpec>);
static_assert(!std::is_constructible_v<Reader<Echo>, Participant&, TopicSpec>);

TopicSpec echo_topic(std::string_view name) {
  TopicSpec spec;
  spec.short_name = name;
  spec.name = name;
  spec.type_name = "thermolio::test::Echo";
  spec.descriptor = &thermolio_test_Echo_desc;
  spec.qos.reliability = Reliability::Reliable;
  spec.qos.history_depth = 0;  // keep all: every sample written arrives
  return spec;
}

// A sample viewing `name` and `bytes`.
Echo echo(const std::string& name, uint32_t count, std::vector<uint8_t>& bytes) {
  Echo msg{};
  msg.name = borrow(name);
  msg.count = count;
  msg.bytes = borrow_sequence<dds_sequence_octet>(std::span<const uint8_t>(bytes));
  return msg;
}

std::string topic_name(dds_entity_t topic) {
  char name[128] = {};
  if (dds_get_name(topic, name, sizeof(name)) < 0) return "(no name)";
  return name;
}

class TopicSpecs : public ::testing::Test {
 protected:
  Participant publisher_side_{ParticipantConfig{}};
  Participant subscriber_side_{ParticipantConfig{}};
};

TEST_F(TopicSpecs, ATypeOutsideTheCatalogueRoundTripsOnATopicOutsideIt) {
  const TopicSpec spec = echo_topic("thermolio/test/echo");
  ASSERT_FALSE(spec.id.has_value());
  Writer<Echo> writer(publisher_side_, spec);
  Reader<Echo> reader(subscriber_side_, spec);
  EXPECT_EQ(&writer.spec(), &spec);
  EXPECT_EQ(&reader.spec(), &spec);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1 && reader.matched_writers() == 1; }));

  const std::string name = "echo-1";
  std::vector<uint8_t> bytes(5000);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 7);
  writer.write(echo(name, 42, bytes), 1'234'567'890);
  const auto got = take_valid(reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(view(got[0].sample->name), "echo-1");
  EXPECT_EQ(got[0].sample->count, 42u);
  const auto received = elements(got[0].sample->bytes);
  EXPECT_EQ(std::vector<uint8_t>(received.begin(), received.end()), bytes);
  EXPECT_EQ(got[0].meta.source_time_ns, 1'234'567'890);
  EXPECT_EQ(topic_name(publisher_side_.topic(spec)), "thermolio/test/echo");
}

TEST_F(TopicSpecs, AWriterWhoseSpecHasAnotherTypeIsRefusedNamingTheTopic) {
  TopicSpec pose_typed = echo_topic("thermolio/test/mistyped");
  pose_typed.descriptor = &thermolio_msg_Pose_desc;
  try {
    Writer<Echo> writer(publisher_side_, pose_typed);
    FAIL() << "created an Echo writer on a Pose topic";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("thermolio/test/mistyped"));
    EXPECT_THAT(e.what(), HasSubstr("thermolio::msg::Pose"));
    EXPECT_THAT(e.what(), HasSubstr("thermolio::test::Echo"));
  }
}

TEST_F(TopicSpecs, AReaderWhoseSpecHasAnotherTypeIsRefusedNamingTheTopic) {
  try {
    Reader<thermolio_msg_Pose> reader(subscriber_side_, topic_spec(TopicId::Health));
    FAIL() << "created a Pose reader on the Health topic";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("thermolio/health"));
  }
  TopicSpec untyped = echo_topic("thermolio/test/untyped");
  untyped.descriptor = nullptr;
  EXPECT_THROW({ Reader<Echo> reader(subscriber_side_, untyped); }, std::invalid_argument);
}

TEST_F(TopicSpecs, SpecsWithTheSameTopicIdButOtherNamesAreOtherTopics) {
  TopicSpec first = topic_spec(TopicId::Pose);
  first.name = "thermolio/test/pose_first";
  TopicSpec second = topic_spec(TopicId::Pose);
  second.name = "thermolio/test/pose_second";
  const dds_entity_t catalogue = publisher_side_.topic(TopicId::Pose);
  const dds_entity_t a = publisher_side_.topic(first);
  const dds_entity_t b = publisher_side_.topic(second);
  EXPECT_NE(a, catalogue);
  EXPECT_NE(b, catalogue);
  EXPECT_NE(a, b);
  EXPECT_EQ(topic_name(a), "thermolio/test/pose_first");
  EXPECT_EQ(topic_name(b), "thermolio/test/pose_second");
  EXPECT_EQ(topic_name(catalogue), "thermolio/pose");
  EXPECT_EQ(publisher_side_.topic(first), a);  // still created once per name

  // And they carry separate streams: a writer of one is not matched with a reader of the other.
  Writer<thermolio_msg_Pose> writer(publisher_side_, first);
  Reader<thermolio_msg_Pose> same(subscriber_side_, first);
  Reader<thermolio_msg_Pose> other(subscriber_side_, second);
  ASSERT_TRUE(eventually([&] { return same.matched_writers() == 1; }));
  EXPECT_EQ(writer.matched_readers(), 1u);
  EXPECT_EQ(other.matched_writers(), 0u);
}

TEST_F(TopicSpecs, ANameAlreadyUsedForAnotherTypeIsRefusedNamingTheTopic) {
  TopicSpec pose_named = echo_topic("thermolio/pose");
  (void)publisher_side_.topic(TopicId::Pose);
  try {
    (void)publisher_side_.topic(pose_named);
    FAIL() << "the Pose topic was returned for an Echo spec";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("thermolio/pose"));
    EXPECT_THAT(e.what(), HasSubstr("thermolio::test::Echo"));
  }
}

TEST_F(TopicSpecs, TakeReusingDeliversEverySampleOfAGrowingAndShrinkingStream) {
  const TopicSpec spec = echo_topic("thermolio/test/reused");
  Writer<Echo> writer(publisher_side_, spec);
  Reader<Echo> reader(subscriber_side_, spec);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  // Sizes that make Cyclone grow the kept buffers, then reuse them for smaller samples.
  const std::vector<size_t> sizes{10, 100000, 3, 0, 250000, 64};
  const std::string name = "reused";
  for (uint32_t i = 0; i < sizes.size(); ++i) {
    std::vector<uint8_t> bytes(sizes[i], static_cast<uint8_t>(i + 1));
    writer.write(echo(name, i, bytes));
    std::optional<uint32_t> count;
    std::vector<uint8_t> received;
    const auto arrived = [&] {
      reader.wait(std::chrono::milliseconds(50));
      for (const Received<Echo>& r : reader.take_reusing(4)) {
        if (!r.meta.valid_data) continue;
        count = r.sample->count;
        const auto e = elements(r.sample->bytes);
        received.assign(e.begin(), e.end());
      }
      return count.has_value();
    };
    ASSERT_TRUE(eventually(arrived)) << "sample " << i;
    EXPECT_EQ(*count, i);
    EXPECT_EQ(received, bytes) << "sample " << i << " of " << sizes[i] << " bytes";
  }
  EXPECT_TRUE(reader.take_reusing().empty());
}

TEST_F(TopicSpecs, TakeReusingTakesSeveralSamplesAtOnce) {
  const TopicSpec spec = echo_topic("thermolio/test/batch");
  Writer<Echo> writer(publisher_side_, spec);
  Reader<Echo> reader(subscriber_side_, spec);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const std::vector<std::string> names{"a", "b", "c"};  // three instances: all kept
  std::vector<uint8_t> bytes{1, 2, 3};
  for (uint32_t i = 0; i < names.size(); ++i) writer.write(echo(names[i], i, bytes));
  writer.wait_for_acks(10.0);
  std::vector<std::string> got;
  ASSERT_TRUE(eventually([&] {
    for (const Received<Echo>& r : reader.take_reusing(2)) got.emplace_back(view(r.sample->name));
    return got.size() >= names.size();
  }));
  EXPECT_THAT(got, ::testing::UnorderedElementsAreArray(names));
}

}  // namespace
}  // namespace thermolio::dds
