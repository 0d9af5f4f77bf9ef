#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "clients/view/CommandRequest.hpp"

namespace thermolio::view {
namespace {

TEST(CommandRequest, PassesTheVerbsAPageOffers) {
  CommandParse p = parse_command_request(R"({"verb": "save", "arguments": {"name": "pier-3"}})");
  ASSERT_TRUE(p.request) << p.error;
  EXPECT_EQ(p.request->verb, "save");
  ASSERT_EQ(p.request->arguments.size(), 1u);
  EXPECT_EQ(p.request->arguments[0], (std::pair<std::string, std::string>{"name", "pier-3"}));
  for (const char* verb : {"start", "stop", "status", "lio-reset"}) {
    EXPECT_TRUE(parse_command_request(std::string(R"({"verb": ")") + verb + "\"}").request) << verb;
  }
  // An empty name is the rig's default name.
  p = parse_command_request(R"({"verb": "save", "arguments": {"name": ""}})");
  ASSERT_TRUE(p.request);
  EXPECT_TRUE(p.request->arguments.empty());
}

TEST(CommandRequest, RefusesEverythingElseWithTheReason) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"not json", "not JSON"},
      {"[1]", "JSON object"},
      {R"({"verb": 3})", "string \"verb\""},
      {R"({"verb": "shutdown"})", "unknown verb \"shutdown\""},
      {R"({"verb": "set-param", "arguments": {"lio.x": "1"}})", "unknown verb"},
      {R"({"verb": "save", "arguments": {"trajectory": "/etc/x"}})", "no argument \"trajectory\""},
      {R"({"verb": "save", "arguments": {"name": 5}})", "must be a string"},
      {R"({"verb": "save", "arguments": "name"})", "must be an object"},
      {R"({"verb": "start", "extra": 1})", "unknown field \"extra\""},
      {R"({"verb": "save", "arguments": {"name": ")" + std::string(300, 'x') + "\"}}", "longer than 256"},
  };
  for (const auto& [body, reason] : cases) {
    const CommandParse p = parse_command_request(body);
    EXPECT_FALSE(p.request) << body;
    EXPECT_NE(p.error.find(reason), std::string::npos) << body << " -> " << p.error;
  }
}

TEST(CommandRequest, TheTokenMustMatchExactly) {
  EXPECT_TRUE(token_matches("Bearer s3cret", "s3cret"));
  EXPECT_FALSE(token_matches("Bearer s3cre", "s3cret"));
  EXPECT_FALSE(token_matches("Bearer s3cretX", "s3cret"));
  EXPECT_FALSE(token_matches("bearer s3cret", "s3cret"));
  EXPECT_FALSE(token_matches("s3cret", "s3cret"));
  EXPECT_FALSE(token_matches("Bearer ", ""));
  EXPECT_FALSE(token_matches("", "s3cret"));
}

TEST(CommandRequest, ReadsTheTokenFileAndNamesItWhenUnusable) {
  const auto path = std::filesystem::temp_directory_path() / ("thermolio-token-" + std::to_string(getpid()));
  std::ofstream(path) << "  abc123 \nsecond line\n";
  EXPECT_EQ(read_token_file(path.string()), "abc123");
  std::ofstream(path) << "\n";
  try {
    read_token_file(path.string());
    FAIL() << "an empty token file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_token_file(path.string()), std::runtime_error);
}

}  // namespace
}  // namespace thermolio::view
