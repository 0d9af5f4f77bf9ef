#include <gtest/gtest.h>

#include "clients/view/PageMessage.hpp"

namespace thermolio::view {
namespace {

TEST(PageMessage, ParsesWhatAPageSends) {
  EXPECT_EQ(std::get<PingMessage>(parse_page_message(R"({"type":"ping","t":12.5})")).t, 12.5);
  EXPECT_EQ(std::get<SeekMessage>(parse_page_message(R"({"type":"seek","position_ns":1798154269590687150})"))
                .position_ns,
            1798154269590687150);
  EXPECT_EQ(std::get<PlayMessage>(parse_page_message(R"({"type":"play","rate":4})")).rate, 4.0);
  EXPECT_EQ(std::get<PlayMessage>(parse_page_message(R"({"type":"play"})")).rate, 1.0);
  EXPECT_TRUE(std::holds_alternative<PauseMessage>(parse_page_message(R"({"type":"pause"})")));
}

TEST(PageMessage, RefusesTheRestWithAReason) {
  for (const char* text : {"", "{", "[]", "3", R"({"t":1})", R"({"type":"rm -rf"})", R"({"type":"seek"})",
                           R"({"type":"seek","position_ns":"x"})", R"({"type":"seek","position_ns":1e300})",
                           R"({"type":"play","rate":0})", R"({"type":"play","rate":1000})"}) {
    const PageMessage m = parse_page_message(text);
    ASSERT_TRUE(std::holds_alternative<RefusedMessage>(m)) << text;
    EXPECT_FALSE(std::get<RefusedMessage>(m).reason.empty());
  }
}

}  // namespace
}  // namespace thermolio::view
