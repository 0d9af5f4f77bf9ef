// check() and DdsError: a failing Cyclone call becomes an exception with Cyclone's own text.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "LoopbackDomain.hpp"
#include "common/dds/Error.hpp"
#include "common/dds/Participant.hpp"

namespace thermolio::dds {
namespace {

using ::testing::HasSubstr;

TEST(DdsError, CheckPassesNonNegativeResultsThrough) {
  EXPECT_EQ(check(0, "zero"), 0);
  EXPECT_EQ(check(17, "a handle"), 17);
}

TEST(DdsError, CarriesCycloneTextForADeleteOfAnInvalidHandle) {
  const dds_return_t rc = dds_delete(123456789);
  ASSERT_LT(rc, 0);
  const std::string cyclone_text = dds_strretcode(rc);
  ASSERT_FALSE(cyclone_text.empty());
  try {
    check(rc, "dds_delete(123456789)");
    FAIL() << "check() accepted " << rc;
  } catch (const DdsError& e) {
    EXPECT_EQ(e.code(), rc);
    EXPECT_EQ(std::string(e.what()),
              "dds_delete(123456789): " + cyclone_text + " (" + std::to_string(rc) + ")");
  }
}

TEST(DdsError, ReportsADeletedParticipant) {
  dds_entity_t handle = 0;
  {
    Participant participant({});
    handle = participant.handle();
    ASSERT_GT(handle, 0);
  }
  try {
    check(dds_delete(handle), "dds_delete(deleted participant)");
    FAIL() << "deleting a deleted participant succeeded";
  } catch (const DdsError& e) {
    EXPECT_LT(e.code(), 0);
    EXPECT_THAT(e.what(), HasSubstr("dds_delete(deleted participant): "));
    EXPECT_THAT(e.what(), HasSubstr(dds_strretcode(e.code())));
  }
}

TEST(DdsError, NamesTheCycloneReturnCode) {
  const DdsError e("dds_take(thermolio/pose)", DDS_RETCODE_BAD_PARAMETER);
  EXPECT_EQ(e.code(), DDS_RETCODE_BAD_PARAMETER);
  EXPECT_THAT(e.what(), HasSubstr("dds_take(thermolio/pose): "));
  EXPECT_THAT(e.what(), HasSubstr(dds_strretcode(DDS_RETCODE_BAD_PARAMETER)));
  EXPECT_THAT(e.what(), HasSubstr("(" + std::to_string(DDS_RETCODE_BAD_PARAMETER) + ")"));
}

}  // namespace
}  // namespace thermolio::dds
