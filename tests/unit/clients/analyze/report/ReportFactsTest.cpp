// What the report states about a session: temperature statistics, the daemon's status.json and the
// trajectory's figures, local times and durations; and how it finds the browser that prints it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "clients/analyze/report/PdfPrinter.hpp"
#include "clients/analyze/report/ReportText.hpp"
#include "clients/analyze/report/RunFacts.hpp"
#include "clients/analyze/report/TemperatureStats.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::analyze::report {
namespace {

TEST(TemperatureStats, PercentilesInterpolateAndNonFiniteValuesAreSkipped) {
  std::vector<float> t;
  for (int i = 0; i <= 100; ++i) t.push_back(static_cast<float>(i));
  t.push_back(std::numeric_limits<float>::quiet_NaN());
  const TemperatureStats s = temperature_stats(t);
  EXPECT_EQ(s.count, 101u);
  EXPECT_DOUBLE_EQ(s.mean_c, 50.0);
  EXPECT_DOUBLE_EQ(s.min_c, 0.0);
  EXPECT_DOUBLE_EQ(s.max_c, 100.0);
  EXPECT_DOUBLE_EQ(s.p5_c, 5.0);
  EXPECT_DOUBLE_EQ(s.p95_c, 95.0);
  const std::vector<float> two{10.0f, 20.0f};
  EXPECT_DOUBLE_EQ(temperature_stats(two).p5_c, 10.5);
  EXPECT_EQ(temperature_stats(std::vector<float>{}).count, 0u);
}

TEST(RunFacts, ReadsTheDaemonsStatusJson) {
  const test::ScratchDir dir("report-facts");
  std::ofstream(dir.file("status.json")) << R"({"lio_status": "tracking", "state": "stopping", "uptime_s": 7.5,
    "sensors": [{"name": "lidar", "state": "connected", "rate_hz": 4598.7, "received": 80000, "dropped": 2,
                 "malformed": 0, "reconnects": 1, "sync_offset_s": 0.001, "sync_drift_ppm": 3.5, "sync_residual_s": 0}],
    "queues": [{"name": "fusion/scans", "capacity": 20, "depth": 0, "dropped": 3}]})";
  const StatusFacts f = read_status_facts(dir.file("status.json"));
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_EQ(f.lio_status, "tracking");
  ASSERT_EQ(f.sensors.size(), 1u);
  EXPECT_EQ(f.sensors[0].received, 80000u);
  EXPECT_EQ(f.sensors[0].dropped, 2u);
  EXPECT_DOUBLE_EQ(f.sensors[0].sync_drift_ppm, 3.5);
  ASSERT_EQ(f.queues.size(), 1u);
  EXPECT_EQ(f.queues[0].dropped, 3u);

  std::ofstream(dir.file("bad.json")) << "{not json";
  EXPECT_NE(read_status_facts(dir.file("bad.json")).error.find("bad.json"), std::string::npos);
  EXPECT_FALSE(read_status_facts(dir.file("missing.json")).error.empty());
}

TEST(RunFacts, TrajectoryLengthDurationAndLargestStep) {
  const test::ScratchDir dir("report-traj");
  std::ofstream(dir.file("t.tum")) << "# t x y z qx qy qz qw\n"
                                      "100.0 0 0 0 0 0 0 1\n"
                                      "100.5 3 4 0 0 0 0 1\n"
                                      "102.0 3 4 1 0 0 0 1\n";
  const TrajectoryFacts f = read_trajectory_facts(dir.file("t.tum"));
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_EQ(f.poses, 3u);
  EXPECT_DOUBLE_EQ(f.duration_s, 2.0);
  EXPECT_DOUBLE_EQ(f.path_length_m, 6.0);
  EXPECT_DOUBLE_EQ(f.largest_step_m, 5.0);
  EXPECT_NEAR(f.start_to_end_m, std::sqrt(26.0), 1e-12);
  EXPECT_FALSE(read_trajectory_facts(dir.file("none.tum")).error.empty());
  EXPECT_TRUE(f.degenerate.empty());
}

// The daemon's comments around a stretch the LIO could not constrain come back as times from the first pose.
TEST(RunFacts, DegenerateStretchesFromTheTrajectoryComments) {
  const test::ScratchDir dir("report-degenerate");
  std::ofstream(dir.file("t.tum"))
      << "# thermolio-daemon LIO trajectory\n"
         "100.0 0 0 0 0 0 0 1\n"
         "# degenerate from 100.500000000: degenerate geometry, weak: translation along world (1.00, 0.00, 0.00)"
         " (the poses up to the next comment are the IMU's prediction along it)\n"
         "100.5 1 0 0 0 0 0 1\n"
         "101.0 2 0 0 0 0 0 1\n"
         "# constrained again from 102.000000000 (degenerate for 1.500 s)\n"
         "102.0 3 0 0 0 0 0 1\n";
  const TrajectoryFacts f = read_trajectory_facts(dir.file("t.tum"));
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_EQ(f.poses, 4u);  // the comments are not poses
  ASSERT_EQ(f.degenerate.size(), 1u);
  EXPECT_DOUBLE_EQ(double(f.degenerate[0].start_ns - f.first_stamp_ns) * 1e-9, 0.5);
  EXPECT_DOUBLE_EQ(f.degenerate[0].duration_s(), 1.5);
  EXPECT_TRUE(f.degenerate[0].ended);
  EXPECT_EQ(f.degenerate[0].detail, "degenerate geometry, weak: translation along world (1.00, 0.00, 0.00)");
}

TEST(ReportText, LocalTimeOfTheSiteAndDurations) {
  // 2026-07-19T14:10:01Z at UTC+8 is 22:10 local; at UTC-3.5 10:40.
  const int64_t utc_ns = 1784470201'000'000'000;
  EXPECT_EQ(local_time_text(utc_ns, 8.0), "2026-07-19 22:10 (UTC+8)");
  EXPECT_EQ(local_time_text(utc_ns, -3.5), "2026-07-19 10:40 (UTC\u22123:30)");
  EXPECT_EQ(duration_text(31.2), "31 s");
  EXPECT_EQ(duration_text(185), "3 min 05 s");
  EXPECT_EQ(duration_text(3725), "1 h 02 min");
}

TEST(PdfPrinter, FindsTheGivenBrowserOrSaysWhatIsMissing) {
  const test::ScratchDir dir("report-pdf");
  const std::string fake = dir.file("chromium");
  std::ofstream(fake) << "#!/bin/sh\nexit 3\n";
  EXPECT_THROW(find_chromium(fake), PdfError);  // not executable yet
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  EXPECT_EQ(find_chromium(fake), std::filesystem::path(fake));
  // A browser that fails: the error names it and its exit code; no PDF is left.
  std::ofstream(dir.file("r.html")) << "<html></html>";
  try {
    print_pdf(fake, dir.file("r.html"), dir.file("r.pdf"), 10);
    FAIL() << "a failing browser printed";
  } catch (const PdfError& e) {
    EXPECT_NE(std::string(e.what()).find("exit code 3"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("r.pdf")));
  EXPECT_EQ(file_url("/a b/r%.html"), "file:///a%20b/r%25.html");
}

}  // namespace
}  // namespace thermolio::analyze::report
