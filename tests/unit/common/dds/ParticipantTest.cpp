// Participant: the domain it joins (CYCLONEDDS_URI, or a profile file through dds_create_domain) and the
// lifetime of participants that share a profile's domain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "HealthSample.hpp"
#include "LoopbackDomain.hpp"
#include "common/dds/Error.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/Writer.hpp"

namespace thermolio::dds {
namespace {

using testing::eventually;
using ::testing::HasSubstr;
using testing::take_valid;

ParticipantConfig profile_config() {
  ParticipantConfig config;
  config.domain_id = testing::profile_domain_id();
  config.profile_path = testing::loopback_profile_path();
  return config;
}

using testing::health;

TEST(Participant, WithoutADomainIdJoinsTheDomainOfCycloneddsUri) {
  Participant participant({});
  EXPECT_EQ(participant.domain_id(), testing::test_domain_id());
  EXPECT_GT(participant.publisher(), 0);
  EXPECT_GT(participant.subscriber(), 0);
}

TEST(Participant, TopicsAreCreatedOnceWithTheCatalogueName) {
  Participant participant({});
  const dds_entity_t pose = participant.topic(TopicId::Pose);
  EXPECT_EQ(participant.topic(TopicId::Pose), pose);
  EXPECT_EQ(participant.topic(topic_spec(TopicId::Pose)), pose);
  char name[64] = {};
  ASSERT_GT(dds_get_name(pose, name, sizeof(name)), 0);
  EXPECT_STREQ(name, "thermolio/pose");
  EXPECT_NE(participant.topic(TopicId::Health), pose);
}

TEST(Participant, GuidsOfTwoParticipantsDiffer) {
  Participant a({}), b({});
  EXPECT_FALSE(same_guid(a.guid(), b.guid()));
  EXPECT_TRUE(same_guid(a.guid(), a.guid()));
  const std::string text = to_string(a.guid());
  ASSERT_EQ(text.size(), 35u) << text;  // 16 bytes in hex, grouped by four
  EXPECT_EQ(text[8], ':');
  EXPECT_EQ(text[17], ':');
  EXPECT_EQ(text[26], ':');
}

TEST(ParticipantProfile, CreatesTheDomainFromTheProfile) {
  Participant participant(profile_config());
  EXPECT_EQ(participant.domain_id(), testing::profile_domain_id());
}

TEST(ParticipantProfile, TwoParticipantsWithTheSameProfileTalk) {
  Participant first(profile_config());
  Participant second(profile_config());  // the domain exists already: it must be joined, not refused
  EXPECT_EQ(second.domain_id(), testing::profile_domain_id());

  Writer<thermolio_msg_Health> writer(first);
  Reader<thermolio_msg_Health> reader(second);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const std::string device = "profile-rig";
  writer.write(health(device, 42));
  const auto got = take_valid(reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(view(got[0].sample->device_id), device);
  EXPECT_EQ(got[0].sample->stamp_ns, 42);
}

TEST(ParticipantProfile, SecondParticipantOutlivesTheFirst) {
  // Components of one program create participants independently and drop them in any order.
  auto first = std::make_unique<Participant>(profile_config());
  Participant second(profile_config());
  first.reset();
  EXPECT_NO_THROW({ EXPECT_EQ(second.domain_id(), testing::profile_domain_id()); });
  EXPECT_NO_THROW({
    Writer<thermolio_msg_Health> writer(second);
    Reader<thermolio_msg_Health> reader(second);
    const std::string device = "survivor";
    writer.write(health(device, 7));
    EXPECT_EQ(take_valid(reader, 1).size(), 1u);
  });
}

TEST(ParticipantProfile, AProfileThatDoesNotExistIsRefusedByPath) {
  ParticipantConfig config;
  config.domain_id = testing::spare_domain_id();
  config.profile_path = "/nonexistent/thermolio/profile.xml";
  try {
    Participant participant(config);
    FAIL() << "created a participant from a missing profile";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/thermolio/profile.xml"));
  }
}

TEST(ParticipantProfile, AProfileThatIsNotCycloneXmlIsRefused) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("thermolio-bad-profile-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << "<CycloneDDS><Domain><NoSuchElement>1</NoSuchElement></Domain></CycloneDDS>\n";
  ParticipantConfig config;
  config.domain_id = testing::spare_domain_id();
  config.profile_path = path.string();
  try {
    Participant participant(config);
    ADD_FAILURE() << "created a participant from an invalid profile";
  } catch (const DdsError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace thermolio::dds
