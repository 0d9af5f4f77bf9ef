// CalibrationStore on files in a temporary folder: every change bumps the revision with its provenance, keeps
// the rig it replaced beside the file and writes atomically; rollback restores the previous parameters as a
// new revision; anything refused (malformed YAML, unknown key, another image size or LiDAR, too large, an
// file that cannot be written) leaves the rig in force unchanged in memory and on disk.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "daemon/calib/CalibrationStore.hpp"
#include "sim/rig/DefaultRig.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::daemon {
namespace {

namespace fs = std::filesystem;
constexpr int64_t kNow = 1'766'120'462'000'000'000;  // 2025-12-19T05:01:02Z

class CalibrationStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.rig_path = dir_ / "rig.yaml";
    start_ = sim::default_rig();
    start_.save_file(config_.rig_path.string());
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // A rig that differs from the default in its extrinsics and gain: what a calibration changes.
  static rig::RigCalibration recalibrated(double gain_k) {
    rig::RigCalibration r = sim::default_rig();
    r.camera.radiometry.gain_k = gain_k;
    r.T_cam_lidar.translation().x() += 0.01;
    r.calibration.source = "thermolio-calib extrinsic --sim";
    return r;
  }
  std::string refusal(CalibrationStore& store, const std::string& yaml, const RunningSensors& running = {}) {
    try {
      store.apply(yaml, "test", running, kNow);
    } catch (const CalibrationRefused& e) {
      return e.what();
    }
    ADD_FAILURE() << "not refused";
    return "";
  }

  thermolio::test::ScratchDir scratch_{"thermolio-calib-store"};
  const fs::path dir_ = scratch_.path();
  CalibrationStoreConfig config_;
  rig::RigCalibration start_;
};

TEST_F(CalibrationStoreTest, ApplyBumpsTheRevisionKeepsThePreviousAndWritesTheFile) {
  CalibrationStore store(config_, start_);
  EXPECT_EQ(store.revision(), 0);
  EXPECT_FALSE(store.previous());
  const rig::RigCalibration& now = store.apply(recalibrated(260).to_yaml(), "calib-host-1", {}, kNow);
  EXPECT_EQ(now.calibration.revision, 1);
  EXPECT_EQ(now.calibration.replaces_revision, 0);
  EXPECT_EQ(now.calibration.applied_by, "calib-host-1");
  EXPECT_EQ(now.calibration.applied_utc, "2025-12-19T05:01:02Z");
  EXPECT_EQ(now.calibration.source, "thermolio-calib extrinsic --sim") << "the file's own source is kept";
  EXPECT_DOUBLE_EQ(now.camera.radiometry.gain_k, 260);
  // On disk: the new rig in force, the old one kept beside it, no temporary left.
  const rig::RigCalibration on_disk = rig::RigCalibration::load_file(config_.rig_path.string());
  EXPECT_EQ(on_disk.calibration.revision, 1);
  EXPECT_TRUE(rig::approx_equal(on_disk, now, 1e-12));
  const rig::RigCalibration kept = rig::RigCalibration::load_file(config_.previous_path().string());
  EXPECT_TRUE(rig::approx_equal(kept, start_, 1e-12));
  EXPECT_FALSE(fs::exists(config_.rig_path.string() + ".tmp"));

  store.apply(recalibrated(270).to_yaml(), "calib-host-1", {}, kNow + 1'000'000'000);
  EXPECT_EQ(store.revision(), 2);
  ASSERT_TRUE(store.previous());
  EXPECT_EQ(store.previous()->calibration.revision, 1);
  EXPECT_DOUBLE_EQ(rig::RigCalibration::load_file(config_.previous_path().string()).camera.radiometry.gain_k,
                   260);
  // A store made again from the files (a restart) finds the kept one.
  std::string problem;
  const auto previous = CalibrationStore::load_previous(config_, &problem);
  ASSERT_TRUE(previous) << problem;
  EXPECT_EQ(previous->calibration.revision, 1);
}

TEST_F(CalibrationStoreTest, TheIncomingRevisionIsIgnored) {
  CalibrationStore store(config_, start_);
  rig::RigCalibration r = recalibrated(255);
  r.calibration.revision = 99;
  r.calibration.replaces_revision = 98;
  EXPECT_EQ(store.apply(r.to_yaml(), "x", {}, kNow).calibration.revision, 1);
}

TEST_F(CalibrationStoreTest, RollbackRestoresThePreviousParametersAsANewRevision) {
  CalibrationStore store(config_, start_);
  EXPECT_THROW(store.rollback("x", kNow), CalibrationRefused) << "nothing to roll back to yet";
  store.apply(recalibrated(260).to_yaml(), "a", {}, kNow);
  store.apply(recalibrated(270).to_yaml(), "a", {}, kNow);
  const rig::RigCalibration& back = store.rollback("b", kNow);
  EXPECT_EQ(back.calibration.revision, 3);
  EXPECT_EQ(back.calibration.replaces_revision, 2);
  EXPECT_EQ(back.calibration.applied_by, "b");
  EXPECT_NE(back.calibration.source.find("rollback to revision 1"), std::string::npos)
      << back.calibration.source;
  EXPECT_DOUBLE_EQ(back.camera.radiometry.gain_k, 260);
  EXPECT_DOUBLE_EQ(rig::RigCalibration::load_file(config_.rig_path.string()).camera.radiometry.gain_k, 260);
  // The rig rolled back from is now the previous one: a second rollback undoes the first.
  EXPECT_DOUBLE_EQ(store.rollback("b", kNow).camera.radiometry.gain_k, 270);
  EXPECT_EQ(store.revision(), 4);
}

TEST_F(CalibrationStoreTest, RefusalsNameTheProblemAndKeepTheRigInForce) {
  CalibrationStore store(config_, start_);
  store.apply(recalibrated(260).to_yaml(), "a", {}, kNow);
  const std::string file_before = read(config_.rig_path);
  const std::string previous_before = read(config_.previous_path());
  const std::string good = recalibrated(300).to_yaml();

  EXPECT_NE(refusal(store, "version: \"1\"\nlidar: [unclosed").find("rig_yaml"), std::string::npos);
  std::string unknown = good;
  unknown.insert(unknown.find("lidar:"), "colour: blue\n");
  EXPECT_NE(refusal(store, unknown).find("colour"), std::string::npos);
  std::string bad_value = good;
  bad_value.replace(bad_value.find("fx_px: "), 7, "fx_px: -");
  EXPECT_NE(refusal(store, bad_value).find("camera.intrinsics.fx_px"), std::string::npos);
  rig::RigCalibration small = recalibrated(300);
  small.camera.intrinsics.width_px = 320;
  small.camera.intrinsics.height_px = 256;
  const std::string size_why = refusal(store, small.to_yaml());
  EXPECT_NE(size_why.find("320 x 256"), std::string::npos) << size_why;
  EXPECT_NE(size_why.find("640 x 512"), std::string::npos) << size_why;
  // The configured camera size wins over the rig's.
  EXPECT_NE(refusal(store, good, RunningSensors{320, 256}).find("running camera delivers 320 x 256"),
            std::string::npos);
  rig::RigCalibration mid70 = recalibrated(300);
  mid70.lidar.model = "mid70";
  EXPECT_NE(refusal(store, mid70.to_yaml()).find("lidar.model"), std::string::npos);
  EXPECT_NE(refusal(store, "").find("empty"), std::string::npos);
  EXPECT_NE(refusal(store, good + std::string(300 * 1024, '#')).find("at most"), std::string::npos);
  EXPECT_THROW(store.apply(good, std::string(1000, 'x'), {}, kNow), CalibrationRefused);
  // Hostile YAML: nesting deep enough to exhaust a recursive parser's stack, and an alias bomb.
  EXPECT_FALSE(refusal(store, "version: " + std::string(100000, '[')).empty());
  EXPECT_FALSE(refusal(store, "version: " + std::string(100000, '{')).empty());
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'k'; ++c) {
    bomb += std::string(1, c) + ": &" + c + " [*" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) +
            ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" +
            char(c - 1) + "]\n";
  }
  EXPECT_FALSE(refusal(store, bomb + good).empty());

  EXPECT_EQ(store.revision(), 1);
  EXPECT_DOUBLE_EQ(store.in_force().camera.radiometry.gain_k, 260);
  EXPECT_EQ(read(config_.rig_path), file_before);
  EXPECT_EQ(read(config_.previous_path()), previous_before);
}

TEST_F(CalibrationStoreTest, AFileThatCannotBeWrittenIsRefusedAndChangesNothing) {
  // The rig file's folder is a regular file: nothing can be written there (whoever runs the test, root too).
  std::ofstream(dir_ / "not-a-folder") << "x";
  CalibrationStoreConfig config = config_;
  config.rig_path = dir_ / "not-a-folder" / "rig.yaml";
  CalibrationStore store(config, start_);
  try {
    store.apply(recalibrated(260).to_yaml(), "a", {}, kNow);
    ADD_FAILURE() << "not refused";
  } catch (const CalibrationRefused& e) {
    EXPECT_NE(std::string(e.what()).find("not-a-folder"), std::string::npos) << e.what();
  }
  EXPECT_EQ(store.revision(), 0);
  EXPECT_FALSE(store.previous());
  EXPECT_DOUBLE_EQ(store.in_force().camera.radiometry.gain_k, start_.camera.radiometry.gain_k);
}

TEST_F(CalibrationStoreTest, ADamagedPreviousFileIsReportedAndIgnored) {
  std::ofstream(config_.previous_path()) << "version: \"1\"\nnonsense: true\n";
  std::string problem;
  EXPECT_FALSE(CalibrationStore::load_previous(config_, &problem));
  EXPECT_NE(problem.find("rig.yaml.previous"), std::string::npos) << problem;
}

TEST(RigCompatibility, SameSensorsAreCompatible) {
  const rig::RigCalibration a = sim::default_rig();
  rig::RigCalibration b = a;
  b.camera.intrinsics.fx_px *= 1.01;
  EXPECT_FALSE(incompatibility(a, b, {}));
  EXPECT_FALSE(incompatibility(a, b, RunningSensors{640, 512}));
  EXPECT_TRUE(incompatibility(a, b, RunningSensors{641, 512}));
}

}  // namespace
}  // namespace thermolio::daemon
