// CommandDispatcher: whatever arrives becomes a result, never an exception or a crash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "daemon/commands/CommandDispatcher.hpp"

namespace thermolio::daemon {
namespace {

using ::testing::HasSubstr;

class Dispatcher : public ::testing::Test {
 protected:
  void SetUp() override {
    dispatcher_.add("status", {}, "status", [this](const CommandRequest& r) {
      ++calls_;
      last_ = r;
      return CommandResult::success("idle", R"({"state":"idle"})");
    });
    dispatcher_.add("save", {"what", "folder"}, "save what=map|trajectory [folder=PATH]",
                    [this](const CommandRequest& r) {
                      ++calls_;
                      last_ = r;
                      return CommandResult::success("saved");
                    });
    dispatcher_.add("set-param", {"*"}, "set-param KEY=VALUE...", [this](const CommandRequest& r) {
      ++calls_;
      last_ = r;
      return CommandResult::success("set " + std::to_string(r.arguments.size()));
    });
    dispatcher_.add("explode", {}, "explode", [](const CommandRequest&) -> CommandResult {
      throw std::runtime_error("disk /out is full");
    });
    dispatcher_.add("explode-oddly", {}, "explode-oddly",
                    [](const CommandRequest&) -> CommandResult { throw 42; });
  }

  CommandDispatcher dispatcher_;
  int calls_ = 0;
  CommandRequest last_;
};

TEST_F(Dispatcher, KnownVerbReachesItsHandlerWithTheRequest) {
  const CommandResult r = dispatcher_.dispatch({"save", {{"what", "map"}, {"folder", "/tmp/x"}}});
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "saved");
  EXPECT_EQ(r.payload_json, "{}");
  EXPECT_EQ(calls_, 1);
  EXPECT_EQ(last_.verb, "save");
  ASSERT_EQ(last_.arguments.size(), 2u);
  EXPECT_EQ(last_.arguments[1].second, "/tmp/x");
  const CommandResult status = dispatcher_.dispatch({"status", {}});
  EXPECT_TRUE(status.ok);
  EXPECT_EQ(status.payload_json, R"({"state":"idle"})");
}

TEST_F(Dispatcher, UnknownVerbIsAnErrorListingTheVerbs) {
  const CommandResult r = dispatcher_.dispatch({"stat", {}});
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("unknown verb 'stat'"));
  EXPECT_THAT(r.message, HasSubstr("explode, explode-oddly, save, set-param, status"));
  EXPECT_EQ(r.payload_json, "{}");
  EXPECT_EQ(calls_, 0);
  EXPECT_EQ(dispatcher_.verbs(), "explode, explode-oddly, save, set-param, status");
}

TEST_F(Dispatcher, VerbsAreMatchedExactly) {
  for (const char* verb : {"", "Status", "status ", " status"}) {
    EXPECT_FALSE(dispatcher_.dispatch({verb, {}}).ok) << "'" << verb << "'";
  }
  EXPECT_EQ(calls_, 0);
}

TEST_F(Dispatcher, UnexpectedArgumentIsRejectedWithTheUsage) {
  CommandResult r = dispatcher_.dispatch({"save", {{"what", "map"}, {"format", "ply"}}});
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("unexpected argument 'format'"));
  EXPECT_THAT(r.message, HasSubstr("usage: save what=map|trajectory [folder=PATH]"));
  r = dispatcher_.dispatch({"status", {{"verbose", "1"}}});
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("usage: status"));
  EXPECT_EQ(calls_, 0);
}

TEST_F(Dispatcher, EmptyArgumentNameIsRejected) {
  const CommandResult r = dispatcher_.dispatch({"save", {{"", "map"}}});
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("empty argument name"));
  EXPECT_FALSE(dispatcher_.dispatch({"set-param", {{"", "1"}}}).ok);
  EXPECT_EQ(calls_, 0);
}

TEST_F(Dispatcher, WildcardAcceptsAnyArgumentName) {
  const CommandResult r =
      dispatcher_.dispatch({"set-param", {{"health.period_s", "2"}, {"log.level", "debug"}, {"x.y.z", ""}}});
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "set 3");
  EXPECT_EQ(calls_, 1);
  EXPECT_EQ(last_.arguments[2].first, "x.y.z");
}

TEST_F(Dispatcher, ThrowingHandlerYieldsAnErrorWithItsMessage) {
  CommandResult r;
  ASSERT_NO_THROW(r = dispatcher_.dispatch({"explode", {}}));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "explode: disk /out is full");
  EXPECT_EQ(r.payload_json, "{}");
  ASSERT_NO_THROW(r = dispatcher_.dispatch({"explode-oddly", {}}));
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("explode-oddly: "));
  EXPECT_THAT(r.message, HasSubstr("unknown error"));
}

TEST_F(Dispatcher, AddingAVerbAgainReplacesIt) {
  dispatcher_.add("status", {"detail"}, "status [detail=1]",
                  [](const CommandRequest&) { return CommandResult::success("replaced"); });
  const CommandResult r = dispatcher_.dispatch({"status", {{"detail", "1"}}});
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "replaced");
}

TEST(CommandResult, FactoriesSetOkAndPayload) {
  const CommandResult ok = CommandResult::success("done", R"({"n":1})");
  EXPECT_TRUE(ok.ok);
  EXPECT_EQ(ok.message, "done");
  EXPECT_EQ(ok.payload_json, R"({"n":1})");
  const CommandResult failed = CommandResult::failure("no");
  EXPECT_FALSE(failed.ok);
  EXPECT_EQ(failed.message, "no");
  EXPECT_EQ(failed.payload_json, "{}");
}

}  // namespace
}  // namespace thermolio::daemon
