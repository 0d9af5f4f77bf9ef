#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "clients/view/ClientQueue.hpp"

namespace thermolio::view {
namespace {

FramePtr named(const std::string& name) { return text_frame({{"name", name}}); }
std::string name_of(const FramePtr& f) {
  return f ? nlohmann::json::parse(f->bytes)["name"].get<std::string>() : "-";
}

std::vector<std::string> drain(ClientQueue& q) {
  std::vector<std::string> out;
  while (FramePtr f = q.pop()) out.push_back(name_of(f));
  return out;
}

TEST(ClientQueue, ControlGoesFirstAndACoalescedMessageKeepsOnlyTheNewest) {
  ClientQueue q;
  q.push_tile(named("tile"), "k");
  q.push_control(named("hello"));
  q.push_control(named("pose1"), "pose");
  q.push_control(named("pose2"), "pose");
  EXPECT_EQ(drain(q), (std::vector<std::string>{"hello", "pose2", "tile"}));
  EXPECT_EQ(q.counters().control_coalesced, 1u);
  EXPECT_TRUE(q.empty());
}

TEST(ClientQueue, ANewerTileRevisionReplacesTheWaitingOneInPlace) {
  ClientQueue q;
  q.push_marker(named("begin"));
  q.push_tile(named("a1"), "a");
  q.push_tile(named("b1"), "b");
  q.push_marker(named("end"));
  q.push_tile(named("a2"), "a");
  EXPECT_EQ(drain(q), (std::vector<std::string>{"begin", "a2", "b1", "end"}));
  const ClientQueueCounters c = q.counters();
  EXPECT_EQ(c.tiles_sent, 2u);
  EXPECT_EQ(c.tiles_replaced, 1u);
  // Sent: a later revision is queued again.
  q.push_tile(named("a3"), "a");
  EXPECT_EQ(drain(q), (std::vector<std::string>{"a3"}));
}

TEST(ClientQueue, ASlowLinkDropsTheOldestScansOfThatStreamOnly) {
  ClientQueue q;
  for (int i = 0; i < 5; ++i) q.push_droppable(named("scanA" + std::to_string(i)), "scan A", 2);
  q.push_droppable(named("imageA"), "image A", 1);
  q.push_droppable(named("scanB0"), "scan B", 2);
  EXPECT_EQ(drain(q), (std::vector<std::string>{"scanA3", "scanA4", "imageA", "scanB0"}));
  EXPECT_EQ(q.counters().droppable_dropped, 3u);
}

TEST(ClientQueue, TilesAndScansTakeTurnsSoNeitherStarves) {
  ClientQueue q;
  for (int i = 0; i < 3; ++i) q.push_tile(named("t" + std::to_string(i)), std::to_string(i));
  q.push_droppable(named("s0"), "scan", 2);
  q.push_droppable(named("s1"), "scan", 2);
  EXPECT_EQ(drain(q), (std::vector<std::string>{"t0", "s0", "t1", "s1", "t2"}));
}

TEST(ClientQueue, CountsWhatWaitsAndWhatWasSent) {
  ClientQueue q;
  const FramePtr a = named("a"), b = named("b");
  q.push_tile(a, "a");
  q.push_control(b);
  ClientQueueCounters c = q.counters();
  EXPECT_EQ(c.waiting_frames, 2u);
  EXPECT_EQ(c.waiting_bytes, a->bytes.size() + b->bytes.size());
  drain(q);
  c = q.counters();
  EXPECT_EQ(c.waiting_frames, 0u);
  EXPECT_EQ(c.waiting_bytes, 0u);
  EXPECT_EQ(c.frames_sent, 2u);
  EXPECT_EQ(c.bytes_sent, a->bytes.size() + b->bytes.size());
}

TEST(Frame, ABinaryFrameIsHeaderLengthHeaderThenPayload) {
  const std::vector<std::uint8_t> payload{'T', 'L', 'C', 'D', 0, 255};
  const FramePtr f = binary_frame({{"type", "tile"}}, payload);
  ASSERT_TRUE(f->binary);
  const auto* b = reinterpret_cast<const std::uint8_t*>(f->bytes.data());
  const std::uint32_t length = b[0] | (b[1] << 8) | (b[2] << 16) | (std::uint32_t(b[3]) << 24);
  EXPECT_EQ(nlohmann::json::parse(f->bytes.substr(4, length)), (nlohmann::json{{"type", "tile"}}));
  EXPECT_EQ(f->bytes.substr(4 + length), std::string(payload.begin(), payload.end()));
}

}  // namespace
}  // namespace thermolio::view

namespace thermolio::view {
namespace {

TEST(ClientQueue, LiveTilesArePacedToTheBudgetAndCoalesceWhileTheyWait) {
  using Clock = ClientQueue::Clock;
  const auto tile = [](const std::string& name) { return text_frame({{"name", name}, {"pad", std::string(2000, 'x')}}); };
  ClientQueue q;
  q.set_live_tile_budget(1000.0);  // bytes per second: each ~2 kB tile puts the budget 2 s in debt
  const Clock::time_point t0 = Clock::now() + std::chrono::milliseconds(1);
  q.push_tile(tile("a"), "a", true, /*paced=*/true);
  EXPECT_EQ(name_of(q.pop(t0)), "a");  // the budget starts with a second's worth
  q.push_tile(tile("b1"), "b", true, true);
  q.push_tile(tile("c1"), "c", true, true);
  const Clock::time_point t1 = t0 + std::chrono::milliseconds(100);
  EXPECT_FALSE(q.pop(t1));  // in debt: the tiles wait
  const auto wait = q.paced_wait(t1);
  ASSERT_TRUE(wait);
  EXPECT_NEAR(std::chrono::duration<double>(*wait).count(), 0.001 * double(tile("a")->bytes.size() - 1000) - 0.1, 0.01);
  q.push_tile(tile("b2"), "b", true, true);  // replaces the waiting b1 in its place
  // Scans are not held back by the tile budget.
  q.push_droppable(named("scan"), "scan", 2);
  EXPECT_EQ(name_of(q.pop(t1)), "scan");
  EXPECT_FALSE(q.pop(t1));
  const Clock::time_point t2 = t1 + *wait + std::chrono::milliseconds(1);
  EXPECT_EQ(name_of(q.pop(t2)), "b2");
  EXPECT_FALSE(q.pop(t2));  // c1 waits for the next refill
  EXPECT_GE(q.counters().tiles_paced, 2u);
  EXPECT_EQ(q.counters().tiles_replaced, 1u);
}

// Tiles larger than a second of the budget (an Avia's near tiles with statistics are ~200 kB): over a long run
// the bytes sent stay within the budget, plus the first second's worth and one tile of overdraw.
TEST(ClientQueue, LargeLiveTilesAverageWithinTheBudget) {
  using Clock = ClientQueue::Clock;
  constexpr double kBudgetBytesPerS = 187'500.0;  // 1.5 Mbit/s
  constexpr std::size_t kTileBytes = 215'000;
  ClientQueue q;
  q.set_live_tile_budget(kBudgetBytesPerS);
  const Clock::time_point t0 = Clock::now() + std::chrono::milliseconds(1);
  std::size_t tile_bytes = 0;
  int pushed = 0;
  constexpr int kSteps = 2000;  // 20 s in 10 ms steps
  for (int step = 0; step < kSteps; ++step) {
    const Clock::time_point now = t0 + std::chrono::milliseconds(10 * step);
    if (step % 67 == 0) {  // 1.5 tiles a second, each a new key
      q.push_tile(text_frame({{"name", "tile"}, {"pad", std::string(kTileBytes, 'x')}}),
                  "k" + std::to_string(pushed++), true, /*paced=*/true);
    }
    if (step % 10 == 0) q.push_droppable(named("scan"), "scan", 2);
    while (FramePtr f = q.pop(now)) {
      if (f->bytes.size() > kTileBytes) tile_bytes += f->bytes.size();
    }
  }
  const double seconds = 0.01 * kSteps;
  EXPECT_LE(double(tile_bytes), kBudgetBytesPerS * (seconds + 1.0) + double(kTileBytes) + 100.0);
  EXPECT_GE(double(tile_bytes), kBudgetBytesPerS * (seconds - 2.0));  // and it does not starve them either
}

TEST(ClientQueue, AModelSequenceIsNotPaced) {
  ClientQueue q;
  q.set_live_tile_budget(1.0);  // a byte a second
  for (int i = 0; i < 5; ++i) q.push_tile(named("t" + std::to_string(i)), std::to_string(i), false, /*paced=*/false);
  EXPECT_EQ(drain(q).size(), 5u);
}

}  // namespace
}  // namespace thermolio::view
