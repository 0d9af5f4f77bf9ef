// TileSchedule, the map_tile bandwidth policy, driven as MapTilePublisher drives it (add the changed tiles,
// begin a round, send the front while the budget allows). The truth is the test's own bookkeeping: the
// bytes per round against the budget arithmetic, when each tile started waiting, and the revision each tile
// has in the (fake or real) map when it is sent.
#include "daemon/fusion/TileSchedule.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/fusion/TileCodec.hpp"

namespace thermolio::daemon {
namespace {

using fusion::TileKey;

// A fake map: every tile has a revision (bumped on change) and an encoded size that depends on it.
struct FakeMap {
  std::map<TileKey, uint64_t> revision;
  std::map<TileKey, std::size_t> size;
  std::vector<TileKey> changed;
  void change(const TileKey& k, std::size_t bytes) {
    ++revision[k];
    size[k] = bytes;
    if (std::find(changed.begin(), changed.end(), k) == changed.end()) changed.push_back(k);
  }
  std::vector<TileKey> take_changed() { return std::exchange(changed, {}); }
};

struct Sent {
  TileKey key;
  uint64_t revision;
  std::size_t bytes;
};

// One publisher round; the sent tiles in order.
std::vector<Sent> run_round(TileSchedule& s, FakeMap& map, double now_s, bool flush = false) {
  s.add_changed(map.take_changed(), now_s);
  s.begin_round();
  std::vector<Sent> out;
  while (flush ? s.front().has_value() : s.round_open()) {
    const TileKey k = *s.front();
    const std::size_t bytes = map.size.at(k);
    if (!flush && !s.may_send(bytes)) break;
    out.push_back({k, map.revision.at(k), bytes});
    s.sent(k, bytes, now_s);
  }
  return out;
}

TEST(TileSchedule, RefusesABudgetThatIsNotPositive) {
  EXPECT_THROW(TileSchedule{0.0}, std::invalid_argument);
  EXPECT_THROW(TileSchedule{-5.0}, std::invalid_argument);
  EXPECT_THROW(TileSchedule{std::numeric_limits<double>::quiet_NaN()}, std::invalid_argument);
  EXPECT_THROW(TileSchedule{std::numeric_limits<double>::infinity()}, std::invalid_argument);
}

TEST(TileSchedule, RandomChangesStayWithinTheBudgetGoLongestWaitingFirstAndAllArriveWithTheirLatestRevision) {
  const double budget = 5000.0;
  const std::size_t oversized = 23000;  // one tile of 4.6 rounds
  TileSchedule s(budget);
  FakeMap map;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> tile(0, 59), bytes(100, 3000), count(0, 12);
  std::vector<TileKey> keys;
  for (int i = 0; i < 60; ++i) keys.push_back({i % 5, i / 5, -1});

  // The test's own bookkeeping of the policy: waiting since (pending tiles), last send.
  std::map<TileKey, double> waiting_since, last_sent;
  std::map<TileKey, uint64_t> sent_revision;
  uint64_t total_bytes = 0;
  std::size_t max_tile = 0, rounds = 0, oversized_rounds = 0;
  const auto round = [&](double now, bool changes) {
    if (changes) {
      for (int n = count(rng); n > 0; --n) {
        const TileKey k = keys[std::size_t(tile(rng))];
        map.change(k, k == keys[17] ? oversized : std::size_t(bytes(rng)));
      }
    }
    for (const TileKey& k : map.changed) {
      if (!waiting_since.count(k)) waiting_since[k] = last_sent.count(k) ? last_sent[k] : now;
    }
    const std::vector<Sent> sent = run_round(s, map, now);
    ++rounds;
    uint64_t round_bytes = 0;
    for (const Sent& t : sent) {
      // Longest-waiting first: no pending tile waited longer (ties by key).
      ASSERT_TRUE(waiting_since.count(t.key));
      const std::pair<double, TileKey> mine{waiting_since[t.key], t.key};
      for (const auto& [k, since] : waiting_since) {
        ASSERT_LE(mine, std::make_pair(since, k)) << "sent " << t.key.ix << "," << t.key.iy << " before a longer wait";
      }
      waiting_since.erase(t.key);
      last_sent[t.key] = now;
      sent_revision[t.key] = t.revision;
      round_bytes += t.bytes;
      max_tile = std::max(max_tile, t.bytes);
    }
    total_bytes += round_bytes;
    // Per round: at most the round's budget plus one round carried over, unless it is the single oversized tile.
    if (round_bytes > 2 * budget) {
      EXPECT_EQ(sent.size(), 1u);
      EXPECT_EQ(sent[0].bytes, oversized);
      ++oversized_rounds;
    }
    // Overall: n rounds of budget, plus at most one tile's overdraft.
    EXPECT_LE(double(total_bytes), double(rounds) * budget + std::max(0.0, double(max_tile) - budget));
    EXPECT_EQ(s.pending_count(), waiting_since.size());
  };
  for (int r = 0; r < 300; ++r) round(r * 0.5, true);
  EXPECT_GT(oversized_rounds, 0u);  // the oversized tile went out, whole
  EXPECT_GT(s.pending_count(), 0u);  // the changes outran the budget: the test exercised the queue
  // No more changes: the queue drains within its bytes / budget rounds (+ the debt), every tile at its latest.
  int drain_rounds = 0;
  while (s.pending_count() > 0 && drain_rounds < 1000) {
    round(150.0 + drain_rounds * 0.5, false);
    ++drain_rounds;
  }
  EXPECT_EQ(s.pending_count(), 0u);
  for (const auto& [k, rev] : map.revision) EXPECT_EQ(sent_revision[k], rev) << k.ix << "," << k.iy;
  const TileScheduleCounters c = s.counters(1000.0);
  EXPECT_EQ(c.bytes_sent, total_bytes);
  EXPECT_EQ(c.pending_tiles, 0u);
  EXPECT_GT(c.longest_wait_s, 0.5);  // tiles did wait whole rounds
}

TEST(TileSchedule, AnOversizedTileGoesFirstAndItsDebtDelaysTheNextRounds) {
  TileSchedule s(1000.0);
  FakeMap map;
  map.change({0, 0, 0}, 3500);
  map.change({1, 0, 0}, 100);
  // Round 1: credit 1000, the 3500 B tile is first in line and goes (debt -2500); the small one waits.
  std::vector<Sent> r = run_round(s, map, 0.0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].key, (TileKey{0, 0, 0}));
  EXPECT_DOUBLE_EQ(s.credit_bytes(), -2500.0);
  // Rounds 2 and 3 pay the debt (-1500, -500); round 4 has 500 B: the 100 B tile goes.
  EXPECT_TRUE(run_round(s, map, 1.0).empty());
  EXPECT_TRUE(run_round(s, map, 2.0).empty());
  r = run_round(s, map, 3.0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].key, (TileKey{1, 0, 0}));
  EXPECT_DOUBLE_EQ(s.counters(3.0).longest_wait_s, 3.0);
}

TEST(TileSchedule, UnusedBudgetCarriesOverOneRoundOnly) {
  TileSchedule s(1000.0);
  FakeMap map;
  for (int r = 0; r < 10; ++r) EXPECT_TRUE(run_round(s, map, r).empty());  // idle
  for (int i = 0; i < 5; ++i) map.change({i, 0, 0}, 900);
  // 1000 carried + 1000 of this round: two tiles of 900, not the ten idle rounds' worth.
  EXPECT_EQ(run_round(s, map, 10.0).size(), 2u);
  EXPECT_EQ(s.pending_count(), 3u);
}

TEST(TileSchedule, ATileChangedWhilePendingStaysOnceAndKeepsItsPlace) {
  TileSchedule s(1000.0);
  FakeMap map;
  map.change({0, 0, 0}, 800);  // waits from t=0
  map.change({1, 0, 0}, 800);
  EXPECT_EQ(run_round(s, map, 0.0).size(), 1u);  // {0,0,0}; {1,0,0} left with 200 B of credit
  map.change({2, 0, 0}, 800);                    // waits from t=1
  map.change({1, 0, 0}, 900);                    // changed again: still waiting from t=0, once
  s.add_changed(map.take_changed(), 1.0);
  EXPECT_EQ(s.pending_count(), 2u);
  EXPECT_EQ(s.front(), (TileKey{1, 0, 0}));
  // A tile sent at t=1 and changed at t=5 waits from t=1: ahead of one first seen at t=2.
  TileSchedule t(1e6);
  t.add_changed(std::vector<TileKey>{{0, 0, 0}}, 0.0);
  t.sent({0, 0, 0}, 10, 1.0);
  t.add_changed(std::vector<TileKey>{{9, 9, 9}}, 2.0);
  t.add_changed(std::vector<TileKey>{{0, 0, 0}}, 5.0);
  EXPECT_EQ(t.front(), (TileKey{0, 0, 0}));
}

TEST(TileSchedule, FlushSendsEverythingPendingRegardlessOfTheBudget) {
  TileSchedule s(100.0);
  FakeMap map;
  for (int i = 0; i < 20; ++i) map.change({i, 1, 2}, 700);
  EXPECT_EQ(run_round(s, map, 0.0).size(), 1u);  // the first, as an overdraft
  const std::vector<Sent> flushed = run_round(s, map, 1.0, true);
  EXPECT_EQ(flushed.size(), 19u);
  EXPECT_EQ(s.pending_count(), 0u);
  EXPECT_EQ(s.counters(1.0).tiles_sent, 20u);
  EXPECT_EQ(s.counters(1.0).bytes_sent, 20u * 700u);
}

TEST(TileSchedule, DroppedTileLeavesTheQueueAndComesBackWhenChanged) {
  TileSchedule s(1000.0);
  s.add_changed(std::vector<TileKey>{{0, 0, 0}, {1, 0, 0}}, 0.0);
  s.drop({0, 0, 0});
  EXPECT_EQ(s.front(), (TileKey{1, 0, 0}));
  s.add_changed(std::vector<TileKey>{{0, 0, 0}}, 1.0);
  EXPECT_EQ(s.pending_count(), 2u);
}

// The real map and codec, looped as MapTilePublisher::round does: a tile re-read when sent goes out with the
// revision and the voxels it has then, light tiles are smaller than full ones, and the budget holds.
TEST(TileSchedule, RealMapTilesGoOutWithTheirNewestContent) {
  fusion::FusionConfig fc;  // 2 cm voxels, 4 m tiles
  fusion::ThermalVoxelMap map(fc, "s");
  const auto fill = [&](float x0, int n, float t_c) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        ASSERT_TRUE(map.add({x0 + 0.05f * float(i) + 0.01f, 0.05f * float(j) + 0.01f, 1.01f}, t_c, 1.0f, 1000, false));
      }
    }
  };
  fill(0.0f, 30, 20.0f);  // tile (0,0,0): 900 voxels
  fill(4.0f, 30, 30.0f);  // tile (1,0,0)
  fusion::TileCodecConfig light;
  light.include_statistics = false;
  light.include_times = false;
  const std::vector<fusion::VoxelRecord> v0 = map.tile_voxels({0, 0, 0});
  const std::size_t light_bytes = fusion::encode_tile(v0, 1000, light).size();
  EXPECT_LT(light_bytes, fusion::encode_tile(v0, 1000).size());

  TileSchedule s(double(light_bytes) * 1.2);  // one tile per round
  std::vector<std::pair<TileKey, uint64_t>> sent;
  std::size_t sent_voxels_of_first = 0;
  const auto round = [&](double now) {
    s.add_changed(map.take_changed_tiles(), now);
    s.begin_round();
    while (s.round_open()) {
      const TileKey k = *s.front();
      const std::vector<fusion::VoxelRecord> v = map.tile_voxels(k);
      const std::vector<uint8_t> bytes = fusion::encode_tile(v, map.tile_stamp_ns(k), light);
      if (!s.may_send(bytes.size())) break;
      EXPECT_LE(double(s.round_bytes() + bytes.size()), 2 * s.budget_bytes_per_round());
      sent.emplace_back(k, map.tile_revision(k));
      if (k == TileKey{0, 0, 0}) sent_voxels_of_first = fusion::decode_tile(bytes, map.tile_stamp_ns(k)).size();
      s.sent(k, bytes.size(), now);
    }
  };
  round(0.0);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].first, (TileKey{0, 0, 0}));
  // Tile (1,0,0) is pending; it changes again, then tile (0,0,0) grows.
  fill(4.0f, 31, 31.0f);
  fill(0.0f, 32, 21.0f);
  round(1.0);
  round(2.0);
  round(3.0);
  ASSERT_EQ(sent.size(), 3u);
  // Both wait since t=0 ((0,0,0) from its send, (1,0,0) from its first change): the tie goes by key.
  EXPECT_EQ(sent[1].first, (TileKey{0, 0, 0}));
  EXPECT_EQ(sent[1].second, map.tile_revision({0, 0, 0}));
  EXPECT_EQ(sent[2].first, (TileKey{1, 0, 0}));
  EXPECT_EQ(sent[2].second, map.tile_revision({1, 0, 0}));
  EXPECT_EQ(sent[2].second, 2u);  // changed twice while it waited: one send, the newest revision
  EXPECT_EQ(sent_voxels_of_first, 32u * 32u);  // decoded: the newest content
  EXPECT_EQ(s.pending_count(), 0u);
}

}  // namespace
}  // namespace thermolio::daemon
