// Ground-truth writers: trajectory.tum against the TUM RGB-D format, parsed back to the same poses, and the
// ground-truth folder with rig.yaml.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/rig/RigCalibration.hpp"
#include "common/util/TumFormat.hpp"
#include "sim/rig/DefaultRig.hpp"
#include "sim/trajectory/GroundTruthWriter.hpp"
#include "sim/trajectory/SimulatedPath.hpp"
#include "sim/trajectory/TumFile.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::sim {
namespace {

std::string temp_dir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("thermolio_truth_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir.string();
}

struct TumPose {
  int64_t stamp_ns = 0;
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();
};

// The file read back through the project's TUM reader, as poses.
std::vector<TumPose> read_tum_file(const std::string& path) {
  std::vector<TumPose> poses;
  for (const util::TumLine& l : util::read_tum_file(path)) {
    TumPose p{l.stamp_ns, Eigen::Isometry3d::Identity()};
    p.T_world_sensor.linear() = Eigen::Quaterniond(l.qw, l.qx, l.qy, l.qz).normalized().toRotationMatrix();
    p.T_world_sensor.translation() = Eigen::Vector3d(l.x_m, l.y_m, l.z_m);
    poses.push_back(p);
  }
  return poses;
}

std::vector<std::string> data_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') out.push_back(line);
  }
  return out;
}

SimulatedPath walk() {
  return SimulatedPath::load_file(thermolio::test::source_path("sim/trajectories/walk.yaml"));
}

TEST(Tum, StampsAreExactNanoseconds) {
  EXPECT_EQ(format_tum_stamp(0), "0.000000000");
  EXPECT_EQ(format_tum_stamp(1), "0.000000001");
  EXPECT_EQ(format_tum_stamp(1765660000123456789LL), "1765660000.123456789");
  EXPECT_EQ(format_tum_stamp(-1500000000LL), "-1.500000000");
  EXPECT_EQ(format_tum_stamp(INT64_MIN), "-9223372036.854775808");
}

TEST(Tum, WrittenFileFollowsTheFormatAndReadsBackToTheSamePoses) {
  const std::string dir = temp_dir("tum");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/trajectory.tum";
  const SimulatedPath t = walk();
  std::vector<TumPose> written;
  const int64_t epoch_ns = 1765660000000000000LL;  // a 2025 UTC stamp: beyond what a double holds in ns
  {
    TumWriter writer(path, "test trajectory\ntimestamp tx ty tz qx qy qz qw");
    for (int i = 0; i < 2000; ++i) {
      const int64_t stamp = epoch_ns + i * 5000000LL + 7;  // 200 Hz, odd nanoseconds
      const Eigen::Isometry3d pose = t.pose_at(i * 0.005);
      writer.write(stamp, pose);
      written.push_back({stamp, pose});
    }
    writer.close();
    EXPECT_EQ(writer.lines_written(), 2000u);
  }
  // The TUM format, checked independently of read_tum_file: eight space-separated numbers, the stamp in
  // seconds, a unit quaternion last (qx qy qz qw).
  const std::vector<std::string> lines = data_lines(path);
  ASSERT_EQ(lines.size(), 2000u);
  const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::istringstream fields(lines[i]);
    std::vector<std::string> f;
    for (std::string x; fields >> x;) f.push_back(x);
    ASSERT_EQ(f.size(), 8u) << lines[i];
    EXPECT_EQ(lines[i].find('\t'), std::string::npos);
    EXPECT_EQ(lines[i].find("  "), std::string::npos);
    for (const std::string& x : f) EXPECT_TRUE(std::regex_match(x, number)) << x;
    EXPECT_TRUE(std::regex_match(f[0], std::regex(R"(\d+\.\d{9})"))) << f[0];
    const double qx = std::strtod(f[4].c_str(), nullptr), qy = std::strtod(f[5].c_str(), nullptr);
    const double qz = std::strtod(f[6].c_str(), nullptr), qw = std::strtod(f[7].c_str(), nullptr);
    EXPECT_NEAR(qx * qx + qy * qy + qz * qz + qw * qw, 1.0, 1e-12);
    // The quaternion is the rotation of the pose, in the x y z w order (checked against Eigen's own).
    const Eigen::Quaterniond q(written[i].T_world_sensor.linear());
    EXPECT_NEAR(std::abs(qx * q.x() + qy * q.y() + qz * q.z() + qw * q.w()), 1.0, 1e-12);
    EXPECT_NEAR(std::strtod(f[1].c_str(), nullptr), written[i].T_world_sensor.translation().x(), 1e-15);
  }
  // Parsed back: the same stamps exactly, the same poses to the last bits.
  const std::vector<TumPose> back = read_tum_file(path);
  ASSERT_EQ(back.size(), written.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].stamp_ns, written[i].stamp_ns);
    EXPECT_TRUE(back[i].T_world_sensor.translation() == written[i].T_world_sensor.translation());
    EXPECT_LT((back[i].T_world_sensor.matrix() - written[i].T_world_sensor.matrix()).cwiseAbs().maxCoeff(),
              1e-14);
  }
}

TEST(Tum, ReaderRejectsMalformedLines) {
  const std::string dir = temp_dir("tum-bad");
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& text) {
    std::ofstream(dir + "/t.tum") << text;
    return dir + "/t.tum";
  };
  EXPECT_THROW(read_tum_file(write("1.0 0 0 0 0 0 0\n")), std::runtime_error);          // 7 fields
  EXPECT_THROW(read_tum_file(write("1.0 0 0 0 0 0 0 2\n")), std::runtime_error);        // norm 2
  EXPECT_THROW(read_tum_file(write("1.0 0 0 x 0 0 0 1\n")), std::runtime_error);        // not a number
  EXPECT_EQ(read_tum_file(write("# c\n1.5 1 2 3 0 0 0 1\n"))[0].stamp_ns, 1500000000);  // comment skipped
  EXPECT_THROW(read_tum_file(dir + "/missing.tum"), std::runtime_error);
  EXPECT_THROW(TumWriter(dir + "/no/such/dir/t.tum"), std::runtime_error);
}

TEST(GroundTruthWriter, WritesRigAndTrajectoryIntoTheTruthFolder) {
  const std::string dir = temp_dir("run.truth");
  rig::RigCalibration rig = default_rig();
  rig.lidar.fixed_offset_s = 3.25e-3;
  rig.camera.serial = "TLSIM0001";
  const SimulatedPath t = walk();
  {
    GroundTruthWriter truth(dir, rig);
    truth.write_text("trajectory.yaml", "kind: walk\n");
    for (int i = 0; i <= 100; ++i) truth.add_pose(i * 10000000LL, t.pose_at(i * 0.01));
    truth.close();
    EXPECT_THROW(truth.write_text("../escape.yaml", "x"), std::invalid_argument);
  }
  EXPECT_TRUE(rig::approx_equal(rig::RigCalibration::load_file(dir + "/rig.yaml"), rig, 1e-12));
  const std::vector<TumPose> poses = read_tum_file(dir + "/trajectory.tum");
  ASSERT_EQ(poses.size(), 101u);
  EXPECT_EQ(poses[100].stamp_ns, 1000000000);
  EXPECT_TRUE(poses[50].T_world_sensor.isApprox(t.pose_at(0.5), 1e-14));
  std::ifstream copy(dir + "/trajectory.yaml");
  std::string text((std::istreambuf_iterator<char>(copy)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "kind: walk\n");
}

}  // namespace
}  // namespace thermolio::sim
