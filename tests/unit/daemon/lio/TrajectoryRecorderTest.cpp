// The trajectory kept by the LIO stage and its TUM file: stamps exact to the nanosecond (integer
// arithmetic, checked against hand-written text), poses read back equal, time order enforced, segments
// marked, the statistics CSV with the columns the benchmark scripts read.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "daemon/lio/LioStatsFile.hpp"
#include "common/util/TumDegenerateNotes.hpp"
#include "common/util/TumFormat.hpp"
#include "daemon/lio/TrajectoryRecorder.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::daemon {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  // This program's scratch folder, removed at exit.
  static const thermolio::test::ScratchDir scratch("thermolio-lio-files");
  const auto d = scratch / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(TumStamp, NineDecimalsExactForAnyStamp) {
  EXPECT_EQ(format_tum_stamp(0), "0.000000000");
  EXPECT_EQ(format_tum_stamp(1), "0.000000001");
  EXPECT_EQ(format_tum_stamp(-1), "-0.000000001");
  EXPECT_EQ(format_tum_stamp(-1'500'000'000), "-1.500000000");
  // A 2026 stamp: 19 digits, more than a double holds; every nanosecond must survive.
  EXPECT_EQ(format_tum_stamp(1'796'000'123'000'000'345), "1796000123.000000345");
  EXPECT_EQ(format_tum_stamp(INT64_MAX), "9223372036.854775807");
  EXPECT_EQ(format_tum_stamp(INT64_MIN), "-9223372036.854775808");
}

TEST(TumLine, EightFieldsReadingBackTheSameDoubles) {
  TrajectoryPose p;
  p.stamp_ns = 1'796'000'123'100'000'000;
  p.p_world_body_m = {1.25, -0.1, 3e-7};
  p.R_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, -0.5, 1).normalized()));
  std::istringstream in(format_tum_line(p));
  std::string t;
  double v[7];
  in >> t;
  for (double& x : v) in >> x;
  ASSERT_FALSE(in.fail());
  EXPECT_EQ(t, "1796000123.100000000");
  EXPECT_EQ(v[0], 1.25);
  EXPECT_EQ(v[1], -0.1);
  EXPECT_EQ(v[2], 3e-7);
  // TUM order: qx qy qz qw (of the normalised quaternion).
  const Eigen::Quaterniond q = p.R_world_body.normalized();
  EXPECT_EQ(v[3], q.x());
  EXPECT_EQ(v[4], q.y());
  EXPECT_EQ(v[5], q.z());
  EXPECT_EQ(v[6], q.w());
}

TEST(TrajectoryRecorder, KeepsTimeOrderAndRefusesWhatBreaksIt) {
  TrajectoryRecorder t;
  EXPECT_TRUE(t.add({100, {1, 0, 0, 0}, {0, 0, 0}, 0, false, ""}));
  EXPECT_TRUE(t.add({200, {1, 0, 0, 0}, {1, 0, 0}, 0, false, ""}));
  EXPECT_FALSE(t.add({200, {1, 0, 0, 0}, {2, 0, 0}, 0, false, ""}));  // same stamp
  EXPECT_FALSE(t.add({150, {1, 0, 0, 0}, {2, 0, 0}, 0, false, ""}));  // back in time
  EXPECT_FALSE(t.add({300, {1, 0, 0, 0}, {std::nan(""), 0, 0}, 0, false, ""}));
  EXPECT_FALSE(t.add({300, {0, 0, 0, 0}, {0, 0, 0}, 0, false, ""}));  // no rotation
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(t.refused(), 4u);
}

TEST(TrajectoryRecorder, WritesTumThatReadsBackAndMarksReinitialisations) {
  const auto dir = temp_dir("tum");
  TrajectoryRecorder t;
  for (int i = 0; i < 5; ++i) {
    Eigen::Quaterniond q(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()));
    t.add({1'796'000'000'000'000'000 + i * 100'000'000LL, q, {0.5 * i, 0, 1.6}, 0, false, ""});
    if (i == 2) t.start_segment();
  }
  const auto path = dir / "sub" / "est.tum";  // the folder is created
  EXPECT_EQ(t.write_tum(path), 5u);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".part"));
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 7u);  // header, 3 poses, the re-initialisation comment, 2 poses
  EXPECT_EQ(lines[0][0], '#');
  EXPECT_EQ(lines[1].substr(0, 21), "1796000000.000000000 ");
  EXPECT_EQ(lines[4], "# re-initialised: a new world frame from here");
  EXPECT_EQ(lines[6].substr(0, 21), "1796000000.400000000 ");
  std::istringstream last(lines[6]);
  std::string stamp;
  double x, y, z, qx, qy, qz, qw;
  last >> stamp >> x >> y >> z >> qx >> qy >> qz >> qw;
  EXPECT_EQ(x, 2.0);
  EXPECT_EQ(z, 1.6);
  EXPECT_NEAR(qz, std::sin(0.2), 1e-15);
  EXPECT_NEAR(qw, std::cos(0.2), 1e-15);
  std::filesystem::remove_all(dir);
}

// What the rig could not observe, the trajectory says: a degenerate stretch is bracketed by comments (TUM
// readers skip them), the first naming the weak directions; the poses in it are written as any other.
TEST(TrajectoryRecorder, MarksDegenerateStretches) {
  const auto dir = temp_dir("degenerate");
  TrajectoryRecorder t;
  const std::string weak = "degenerate geometry, weak: translation along world (1.00, 0.00, 0.00)";
  for (int i = 0; i < 6; ++i) {
    const bool degenerate = i == 2 || i == 3;
    t.add({1'796'000'000'000'000'000 + i * 100'000'000LL, {1, 0, 0, 0}, {0.5 * i, 0, 1.6}, 0, degenerate,
           degenerate ? weak : ""});
  }
  EXPECT_EQ(t.write_tum(dir / "est.tum"), 6u);
  const auto lines = lines_of(dir / "est.tum");
  ASSERT_EQ(lines.size(), 9u);  // header, 2 poses, "degenerate", 2 poses, "constrained", 2 poses
  EXPECT_EQ(lines[3], "# degenerate from 1796000000.200000000: " + weak +
                          " (the poses up to the next comment are the IMU's prediction along it)");
  EXPECT_EQ(lines[4].substr(0, 21), "1796000000.200000000 ");
  EXPECT_EQ(lines[6], "# constrained again from 1796000000.400000000 (degenerate for 0.200 s)");
  EXPECT_EQ(lines[7].substr(0, 21), "1796000000.400000000 ");

  // What the analysis reads back: the stretch, its end and its words; the poses read as plain TUM.
  const auto stretches = util::read_degenerate_stretches((dir / "est.tum").string());
  ASSERT_EQ(stretches.size(), 1u);
  EXPECT_EQ(stretches[0].start_ns, 1'796'000'000'200'000'000);
  EXPECT_EQ(stretches[0].end_ns, 1'796'000'000'400'000'000);
  EXPECT_TRUE(stretches[0].ended);
  EXPECT_EQ(stretches[0].detail, weak);
  EXPECT_EQ(util::read_tum_file((dir / "est.tum").string()).size(), 6u);

  // A file that ends inside a stretch: it closes at the last pose.
  t.add({1'796'000'000'600'000'000, {1, 0, 0, 0}, {3, 0, 1.6}, 0, true, weak});
  t.add({1'796'000'000'700'000'000, {1, 0, 0, 0}, {3.5, 0, 1.6}, 0, true, weak});
  t.write_tum(dir / "open.tum");
  const auto open = util::read_degenerate_stretches((dir / "open.tum").string());
  ASSERT_EQ(open.size(), 2u);
  EXPECT_FALSE(open[1].ended);
  EXPECT_EQ(open[1].start_ns, 1'796'000'000'600'000'000);
  EXPECT_NEAR(open[1].duration_s(), 0.1, 1e-12);
  EXPECT_TRUE(util::read_degenerate_stretches((dir / "missing.tum").string()).empty());
  std::filesystem::remove_all(dir);
}

TEST(TrajectoryRecorder, UnwritablePathIsNamed) {
  TrajectoryRecorder t;
  t.add({1, {1, 0, 0, 0}, {0, 0, 0}, 0, false, ""});
  try {
    t.write_tum("/proc/no/such/dir/est.tum");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/no/such/dir"), std::string::npos) << e.what();
  }
}

TEST(LioStatsFile, HeaderAndRowsAsTheBenchmarkScriptsReadThem) {
  const auto dir = temp_dir("stats");
  {
    LioStatsFile f(dir / "stats.csv");
    f.write({1'796'000'000'100'000'000, 4.25, 3, 1834, "tracking", true, 120345, 52'000'000, 0.0213});
    f.write({1'796'000'000'200'000'000, 0.0004, 0, 0, "initialising", false, 0, 1, 0});
    f.flush();
    EXPECT_EQ(f.rows(), 2u);
  }
  const auto lines = lines_of(dir / "stats.csv");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "stamp_ns,processing_ms,iterations,residuals,status,stationary,map_points,rss_bytes,min_eigenvalue");
  EXPECT_EQ(lines[1], "1796000000100000000,4.250,3,1834,tracking,1,120345,52000000,0.0213");
  EXPECT_EQ(lines[2], "1796000000200000000,0.000,0,0,initialising,0,0,1,0");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace thermolio::daemon
