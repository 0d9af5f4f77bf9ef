#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "common/session/SessionFolder.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::session {
namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// A session folder as the daemon saves one: every file its manifest names, the rig file's text given.
void make_session(const std::filesystem::path& dir, const std::string& device, int64_t start_ns,
                  const std::string& rig_text = "version: 1\n", bool with_map = true) {
  SessionManifest m;
  m.device_id = device;
  m.site = "overpass";
  m.session_id = "s-" + device;
  m.software_version = "test";
  m.start_ns = start_ns;
  m.end_ns = start_ns + 60'000'000'000LL;
  m.utc_offset_h = 8;
  m.files = {{"trajectory", "trajectory.tum"}, {"rig", "rig.yaml"}};
  if (with_map) m.files["map"] = "map.tlmap";
  write(dir / "trajectory.tum", "1 0 0 0 0 0 0 1\n");
  write(dir / "rig.yaml", rig_text);
  if (with_map) write(dir / "map.tlmap", "TLMAP");
  write(dir / kManifestFile, to_json(m).dump(2));
}

std::string load_error(const std::filesystem::path& dir) {
  try {
    load_session(dir);
  } catch (const SessionError& e) {
    return e.what();
  }
  return "";
}

TEST(SessionFolder, LoadsTheManifestAndFindsItsFiles) {
  test::ScratchDir tmp;
  make_session(tmp / "a", "sim-rig", 1'000);
  const SessionFolder s = load_session(tmp / "a");
  EXPECT_EQ(s.name(), "a");
  EXPECT_EQ(s.manifest.device_id, "sim-rig");
  EXPECT_EQ(s.file("map"), tmp / "a" / "map.tlmap");
  EXPECT_EQ(s.rig_sha256.size(), 64u);
  EXPECT_THROW(s.file("cloud"), SessionError);
}

TEST(SessionFolder, SaysWhatIsWrongWithAFolder) {
  test::ScratchDir tmp;
  EXPECT_EQ(load_error(tmp / "none"), (tmp / "none").string() + ": not a folder");
  std::filesystem::create_directories(tmp / "old");
  write(tmp / "old" / "map.tlmap", "TLMAP");
  EXPECT_EQ(load_error(tmp / "old"), (tmp / "old").string() +
                                         ": no session.json (not a saved session, or saved by a version before "
                                         "session manifests: save it again)");
  make_session(tmp / "gone", "sim-rig", 1'000);
  std::filesystem::remove(tmp / "gone" / "map.tlmap");
  EXPECT_EQ(load_error(tmp / "gone"),
            (tmp / "gone").string() + ": session.json names map file map.tlmap, which is not there");
  write(tmp / "bad" / kManifestFile, "{\"format\": ");
  EXPECT_NE(load_error(tmp / "bad").find("session.json: not JSON"), std::string::npos) << load_error(tmp / "bad");
  const SessionFolder lidar_only = [&] {
    make_session(tmp / "nomap", "sim-rig", 1'000, "version: 1\n", /*with_map=*/false);
    return load_session(tmp / "nomap");
  }();
  try {
    lidar_only.file("map");
    ADD_FAILURE() << "a session without a map gave one";
  } catch (const SessionError& e) {
    EXPECT_EQ(std::string(e.what()), (tmp / "nomap").string() +
                                         ": no map (saved without the thermal fusion: fusion.enabled or "
                                         "lio.enabled false)");
  }
}

TEST(SessionFolder, ASiteListsItsSessionsByStartAndSkipsWhatIsNoSession) {
  test::ScratchDir tmp;
  make_session(tmp / "site" / "evening", "sim-rig", 3'000);
  make_session(tmp / "site" / "morning", "sim-rig", 1'000);
  std::filesystem::create_directories(tmp / "site" / "notes");
  write(tmp / "site" / "readme.txt", "not a folder");
  const Site site = load_site(tmp / "site");
  ASSERT_EQ(site.sessions.size(), 2u);
  EXPECT_EQ(site.sessions[0].name(), "morning");
  EXPECT_EQ(site.sessions[1].name(), "evening");
  ASSERT_EQ(site.skipped.size(), 1u);
  EXPECT_EQ(site.skipped[0].rfind("notes: ", 0), 0u) << site.skipped[0];
  EXPECT_THROW(load_site(tmp / "site" / "notes"), SessionError);
}

TEST(SessionFolder, ConsistencyErrorsAndWarnings) {
  test::ScratchDir tmp;
  make_session(tmp / "a", "sim-rig", 1'000);
  make_session(tmp / "b", "sim-rig", 2'000);
  make_session(tmp / "recalibrated", "sim-rig", 3'000, "version: 1\n# another calibration\n");
  make_session(tmp / "other", "rig-2", 4'000);
  make_session(tmp / "nomap", "sim-rig", 5'000, "version: 1\n", false);
  const auto load = [&](const char* name) { return load_session(tmp / name); };

  Consistency c = check_consistency({load("a"), load("b")}, {"map", "trajectory"});
  EXPECT_TRUE(c.errors.empty());
  EXPECT_TRUE(c.warnings.empty());

  c = check_consistency({load("a"), load("recalibrated"), load("other")}, {"map"});
  EXPECT_TRUE(c.errors.empty());
  ASSERT_EQ(c.warnings.size(), 2u);
  EXPECT_EQ(c.warnings[0], "different calibrations of sim-rig: the rig files of a and recalibrated differ");
  EXPECT_EQ(c.warnings[1], "different rigs: a is sim-rig, other is rig-2");

  c = check_consistency({load("a"), load("nomap"), load("a")}, {"map", "trajectory"});
  ASSERT_EQ(c.errors.size(), 2u);
  EXPECT_EQ(c.errors[0], (tmp / "nomap").string() +
                             ": no map (saved without the thermal fusion: fusion.enabled or lio.enabled false)");
  EXPECT_EQ(c.errors[1], (tmp / "a").string() + ": given twice");
}

}  // namespace
}  // namespace thermolio::session
