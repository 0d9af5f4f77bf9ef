// The daemon has no built-in rig: DaemonConfig::load_rig() refuses a camera (a driver on, or a replayed
// recording with raw/thermal channels) without rig.file, naming the key and what to do, and runs a LiDAR
// alone on rig::lidar_only_rig().
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"
#include "daemon/DaemonConfig.hpp"
#include "sim/rig/DefaultRig.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::daemon {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  // This program's scratch folder, removed at exit.
  static const thermolio::test::ScratchDir dir("thermolio-rig-requirement");
  return dir.path();
}

// A recording whose channels carry `topics` for device "rig-a" (no messages needed: the channel says it).
fs::path recording_with(const std::string& name, std::initializer_list<dds::TopicId> topics) {
  const fs::path path = temp_dir() / name;
  mcap::McapWriter writer;
  writer.open(path);
  recording::TopicChannels channels(writer);
  for (const dds::TopicId t : topics) channels.channel(dds::topic_spec(t), "rig-a");
  writer.close();
  return path;
}

std::string refusal(const DaemonConfig& c) {
  try {
    (void)c.load_rig();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.key(), "rig.file") << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no refusal";
  return {};
}

TEST(RigRequirement, ACameraWithoutARigFileIsRefused) {
  DaemonConfig c;
  c.camera.driver = "aravis";
  const std::string why = refusal(c);
  EXPECT_NE(why.find("sensors.camera.driver aravis"), std::string::npos) << why;
  EXPECT_NE(why.find("--rig"), std::string::npos) << why;
  EXPECT_NE(why.find("deploy/config/sim-rig.yaml"), std::string::npos) << why;
}

TEST(RigRequirement, AReplayWithThermalFramesWithoutARigFileIsRefused) {
  DaemonConfig c;
  c.replay_file = recording_with("thermal.mcap", {dds::TopicId::RawLidar, dds::TopicId::RawThermal}).string();
  const std::string why = refusal(c);
  EXPECT_NE(why.find("thermal.mcap has thermal frames"), std::string::npos) << why;
  // Another device's camera does not count.
  c.replay_device_id = "rig-b";
  EXPECT_TRUE(rig::approx_equal(c.load_rig(), rig::lidar_only_rig(), 0.0));
}

TEST(RigRequirement, ALidarAloneRunsOnTheLidarOnlyRig) {
  DaemonConfig c;
  EXPECT_TRUE(rig::approx_equal(c.load_rig(), rig::lidar_only_rig(), 0.0));
  // A replay decides by its recording, whatever the camera driver says.
  c.camera.driver = "aravis";
  c.replay_file = recording_with("lidar.mcap", {dds::TopicId::RawLidar, dds::TopicId::RawImu}).string();
  EXPECT_TRUE(rig::approx_equal(c.load_rig(), rig::lidar_only_rig(), 0.0));
}

TEST(RigRequirement, TheRigFileIsLoadedWhenGiven) {
  DaemonConfig c;
  c.camera.driver = "aravis";
  const rig::RigCalibration rig = sim::default_rig();
  c.rig_file = (temp_dir() / "rig.yaml").string();
  rig.save_file(c.rig_file);
  EXPECT_TRUE(rig::approx_equal(c.load_rig(), rig, 1e-12));
}

}  // namespace
}  // namespace thermolio::daemon
