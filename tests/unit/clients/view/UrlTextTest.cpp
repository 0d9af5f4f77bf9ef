#include <gtest/gtest.h>

#include "clients/view/UrlText.hpp"

namespace thermolio::view {
namespace {

TEST(UrlText, DecodesEscapesOnceAndRefusesBadOnes) {
  EXPECT_EQ(percent_decode("rig%2Da"), "rig-a");
  EXPECT_EQ(percent_decode("%252e"), "%2e");  // once: a double-encoded dot stays encoded
  EXPECT_FALSE(percent_decode("%"));
  EXPECT_FALSE(percent_decode("%4"));
  EXPECT_FALSE(percent_decode("%zz"));
  EXPECT_FALSE(percent_decode("a%00b"));
  EXPECT_FALSE(percent_decode("a%0ab"));
  EXPECT_EQ(percent_decode("a+b"), "a+b");
  EXPECT_EQ(percent_decode("a+b", true), "a b");
}

TEST(UrlText, FindsQueryParameters) {
  EXPECT_EQ(target_path("/ws?rig=a#x"), "/ws");
  EXPECT_EQ(query_parameter("/ws?x=1&rig=rig%20b", "rig"), "rig b");
  EXPECT_EQ(query_parameter("/ws?rig", "rig"), "");
  EXPECT_FALSE(query_parameter("/ws", "rig"));
  EXPECT_FALSE(query_parameter("/ws?rigs=a", "rig"));
  EXPECT_FALSE(query_parameter("/ws?rig=%zz", "rig"));
}

}  // namespace
}  // namespace thermolio::view
