#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/session/SessionManifest.hpp"

namespace thermolio::session {
namespace {

// 2026-07-15T04:45:00Z: 12:45 at UTC+8 (the overpass scene's site), 23:45 the day before at UTC-5.
constexpr int64_t kUtc0445 = 1'784'090'700'000'000'000LL;

SessionManifest sample() {
  SessionManifest m;
  m.device_id = "sim-rig";
  m.site = "overpass";
  m.session_id = "20260715T044500Z-sim-rig";
  m.software_version = "0.1.0 (test)";
  m.saved_ns = kUtc0445 + 120'000'000'000LL;
  m.start_ns = kUtc0445;
  m.end_ns = kUtc0445 + 90'500'000'000LL;
  m.utc_offset_h = 8.0;
  m.poses = 905;
  m.trajectory_segments = 1;
  m.map_voxels = 186'128;
  m.files = {{"map", "map.tlmap"}, {"trajectory", "trajectory.tum"}, {"rig", "rig.yaml"}};
  return m;
}

std::string error_of(const nlohmann::json& j) {
  try {
    manifest_from_json(j, "s/session.json");
  } catch (const SessionError& e) {
    return e.what();
  }
  return "";
}

TEST(SessionManifest, LocalTimeOfDayFromUtcAndTheSiteOffset) {
  EXPECT_NEAR(local_time_of_day_h(kUtc0445, 8.0), 12.75, 1e-9);
  EXPECT_NEAR(local_time_of_day_h(kUtc0445, -5.0), 23.75, 1e-9);
  EXPECT_NEAR(local_time_of_day_h(kUtc0445, 0.0), 4.75, 1e-9);
  EXPECT_NEAR(local_time_of_day_h(kUtc0445 + 20 * 3'600'000'000'000LL, 8.0), 8.75, 1e-9);  // the next day
  EXPECT_NEAR(local_time_of_day_h(-3'600'000'000'000LL, 0.0), 23.0, 1e-9);                 // before 1970
  EXPECT_NEAR(local_time_of_day_h(kUtc0445 + 1, 8.0), 12.75, 1e-9);  // a nanosecond later: no precision lost
}

TEST(SessionManifest, ClockTextIsHoursAndMinutesRoundedAndGoesRound) {
  EXPECT_EQ(clock_text(0.0), "00:00");
  EXPECT_EQ(clock_text(12.75), "12:45");
  EXPECT_EQ(clock_text(9.0 + 5.0 / 60.0), "09:05");
  EXPECT_EQ(clock_text(13.0 + 29.4 / 60.0), "13:29");
  EXPECT_EQ(clock_text(13.0 + 29.6 / 60.0), "13:30");  // to the nearest minute, not cut
  EXPECT_EQ(clock_text(23.0 + 59.4 / 60.0), "23:59");
  EXPECT_EQ(clock_text(23.0 + 59.6 / 60.0), "00:00");  // rounds to 24:00, which the clock shows as midnight
  EXPECT_EQ(clock_text(24.0), "00:00");
  EXPECT_EQ(clock_text(-0.25), "23:45");  // a quarter of an hour before midnight
  EXPECT_EQ(clock_text(local_time_of_day_h(kUtc0445, -5.0)), "23:45");
}

TEST(SessionManifest, RoundTripsThroughJsonWithItsTimesOfDay) {
  const SessionManifest m = sample();
  const nlohmann::json j = to_json(m);
  EXPECT_EQ(j["format"], "thermolio-session");
  EXPECT_EQ(j["start_utc"], "2026-07-15T04:45:00.000Z");
  EXPECT_NEAR(j["time_of_day_start_h"].get<double>(), 12.75, 1e-9);
  EXPECT_NEAR(j["time_of_day_end_h"].get<double>(), 12.75 + 90.5 / 3600.0, 1e-9);
  const SessionManifest back = manifest_from_json(nlohmann::json::parse(j.dump()), "test");
  EXPECT_EQ(back.device_id, m.device_id);
  EXPECT_EQ(back.site, m.site);
  EXPECT_EQ(back.session_id, m.session_id);
  EXPECT_EQ(back.start_ns, m.start_ns);
  EXPECT_EQ(back.end_ns, m.end_ns);
  EXPECT_EQ(back.utc_offset_h, m.utc_offset_h);
  EXPECT_EQ(back.poses, m.poses);
  EXPECT_EQ(back.map_voxels, m.map_voxels);
  EXPECT_EQ(back.files, m.files);
}

TEST(SessionManifest, WithoutPosesThereIsNoTimeOfDay) {
  SessionManifest m = sample();
  m.start_ns = m.end_ns = 0;
  const nlohmann::json j = to_json(m);
  EXPECT_FALSE(j.contains("time_of_day_start_h"));
  EXPECT_FALSE(manifest_from_json(j, "test").has_data_span());
}

TEST(SessionManifest, MalformedManifestsAreRefusedNamingTheFileAndTheKey) {
  const nlohmann::json good = to_json(sample());
  EXPECT_EQ(error_of(good), "");
  EXPECT_EQ(error_of(nlohmann::json::array()), "s/session.json: not a JSON object");
  nlohmann::json j = good;
  j["format"] = "ros-bag";
  EXPECT_EQ(error_of(j), "s/session.json: format \"ros-bag\", not \"thermolio-session\"");
  j = good;
  j["version"] = 2;
  EXPECT_EQ(error_of(j), "s/session.json: version 2; this program reads version 1");
  j = good;
  j.erase("device_id");
  EXPECT_EQ(error_of(j), "s/session.json: no \"device_id\"");
  j = good;
  j["poses"] = "many";
  EXPECT_EQ(error_of(j), "s/session.json: \"poses\" is string, not the type expected");
  j = good;
  j["start_ns"] = good["end_ns"].get<int64_t>() + 1;
  EXPECT_EQ(error_of(j), "s/session.json: start_ns after end_ns");
  j = good;
  j["utc_offset_h"] = 15;
  EXPECT_EQ(error_of(j), "s/session.json: utc_offset_h beyond +-14 h");
  for (const char* hostile : {"../../etc/passwd", "/etc/passwd", "sub/map.tlmap", "..", ""}) {
    j = good;
    j["files"]["map"] = hostile;
    EXPECT_EQ(error_of(j), "s/session.json: files.map \"" + std::string(hostile) + "\" is not a file name of the folder")
        << hostile;
  }
}

TEST(SessionManifest, BytesThatAreNoManifestAreASessionErrorWhateverTheirFault) {
  // The fuzzer's find: a number beyond any type is nlohmann's out_of_range, not a parse_error.
  for (const char* text : {"", "{", "[1, 2]", "{\"format\": 1E9999999}", "\xff\xfe", "{\"format\": \"thermolio-session\"}"}) {
    EXPECT_THROW(parse_manifest(text, "s/session.json"), SessionError) << text;
  }
  EXPECT_EQ(parse_manifest(to_json(sample()).dump(), "s/session.json").device_id, "sim-rig");
}

TEST(SessionManifest, AMergedSessionSaysWhatItWasMergedFrom) {
  EXPECT_FALSE(to_json(sample()).contains("merged_from"));  // a session the daemon saved
  SessionManifest m = sample();
  m.merged_from = {{"west", "20260715T044500Z-sim-rig"}, {"east", "20260715T050000Z-sim-rig"}};
  const nlohmann::json j = to_json(m);
  ASSERT_TRUE(j["merged_from"].is_array());
  EXPECT_EQ(j["merged_from"][1]["folder"], "east");
  EXPECT_EQ(manifest_from_json(nlohmann::json::parse(j.dump()), "test").merged_from, m.merged_from);
  nlohmann::json wrong = j;
  wrong["merged_from"] = "west";
  EXPECT_EQ(error_of(wrong), "s/session.json: \"merged_from\" is string, not an array");
  wrong["merged_from"] = nlohmann::json::array({{{"folder", "west"}}});
  EXPECT_EQ(error_of(wrong), "s/session.json: merged_from[0]: no \"session_id\"");
}

}  // namespace
}  // namespace thermolio::session
