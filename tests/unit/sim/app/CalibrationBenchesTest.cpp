// The calibration benches of thermolio-sim (blackbody-bench, checkerboard-views) against the models they run,
// called independently: the PNG frames hold exactly the bench's DN, the CSVs exactly its times and true
// corners, and the truth rig is the simulated one. And the shipped deploy/config/sim-rig.yaml is that rig.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "sim/app/BlackbodyBenchRun.hpp"
#include "sim/app/CheckerboardViewsRun.hpp"
#include "sim/app/SimOptions.hpp"
#include "sim/calib/blackbody/BlackbodyRig.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::sim {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("thermolio_calib_benches_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CalibrationBenches, BlackbodyBenchWritesTheBenchsFramesAndTimes) {
  BlackbodyBenchOptions o;
  o.out_dir = temp_dir("bench").string();
  o.series = {{"a", {30.0, 40.0}}, {"b", {35.0}}};
  o.dwell_s = 20.0;
  o.frame_interval_s = 5.0;
  o.seed = 3;
  const BlackbodyBenchReport report = run_blackbody_bench(o);
  EXPECT_EQ(report.frames, 12u);

  // The same bench, stepped the same way here: the series continue on one bench.
  BlackbodyRigConfig c;
  c.imager.width_px = 640;
  c.imager.height_px = 512;
  c.imager.seed = o.seed * 7919 + 3;
  c.dwell_s = o.dwell_s;
  c.frame_interval_s = o.frame_interval_s;
  BlackbodyRig bench(c);
  for (const auto& series : o.series) {
    const std::vector<std::string> csv = lines_of(fs::path(o.out_dir) / series.name / "references.csv");
    ASSERT_EQ(csv.size(), 1 + 4 * series.set_points_c.size());
    EXPECT_EQ(csv[0], "file,temperature_c,time_s");
    std::size_t row = 1;
    for (std::size_t k = 0; k < series.set_points_c.size(); ++k) {
      const BlackbodyDwell d = bench.dwell(series.set_points_c[k]);
      for (std::size_t i = 0; i < d.frames.size(); ++i, ++row) {
        std::istringstream cells(csv[row]);
        std::string file, temperature, time;
        std::getline(cells, file, ',');
        std::getline(cells, temperature, ',');
        std::getline(cells, time, ',');
        EXPECT_EQ(std::stod(temperature), series.set_points_c[k]);
        EXPECT_EQ(std::stod(time), d.truth[i].time_s) << csv[row];
        const cv::Mat png =
            cv::imread((fs::path(o.out_dir) / series.name / file).string(), cv::IMREAD_UNCHANGED);
        ASSERT_EQ(png.type(), CV_16UC1) << file;
        EXPECT_EQ(cv::norm(png, d.frames[i], cv::NORM_INF), 0.0) << file;
      }
    }
  }
  EXPECT_TRUE(
      rig::approx_equal(rig::RigCalibration::load_file(report.truth_rig), simulated_rig(SimOptions{}), 1e-15));
  o.series = {{"truth", {30.0}}};
  EXPECT_THROW(run_blackbody_bench(o), std::invalid_argument);
}

TEST(CalibrationBenches, CheckerboardViewsWritesFramesAndTrueCorners) {
  CheckerboardViewsOptions o;
  o.out_dir = temp_dir("views").string();
  o.views = 2;
  o.seed = 5;
  const CheckerboardViewsReport report = run_checkerboard_views(o);
  ASSERT_EQ(report.frames, 2u);

  const rig::RigCalibration truth = simulated_rig(SimOptions{});
  ThermalImagerConfig imager;
  imager.netd_mk = o.netd_mk;
  imager.seed = o.seed;
  HeatedCheckerboardRenderer renderer(o.board, truth.camera.intrinsics, imager);
  const auto poses = random_checkerboard_poses(renderer, o.views, o.seed, o.poses);
  const std::vector<std::string> csv = lines_of(report.true_corners_csv);
  EXPECT_EQ(csv[0], "frame,corner,x_px,y_px");
  std::size_t row = 1;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    CheckerboardFrame frame = renderer.render(poses[k], 1.0 + 2.0 * double(k));
    const std::string name = "sim-00" + std::to_string(k);
    const cv::Mat png =
        cv::imread((fs::path(report.frames_dir) / (name + ".png")).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(png.type(), CV_16UC1);
    EXPECT_EQ(
        cv::norm(png, cv::Mat(frame.height_px, frame.width_px, CV_16UC1, frame.dn.data()), cv::NORM_INF),
        0.0);
    for (std::size_t i = 0; i < frame.true_corners_px.size(); ++i, ++row) {
      ASSERT_LT(row, csv.size());
      std::istringstream cells(csv[row]);
      std::string f, corner, x, y;
      std::getline(cells, f, ',');
      std::getline(cells, corner, ',');
      std::getline(cells, x, ',');
      std::getline(cells, y, ',');
      EXPECT_EQ(f, name);
      EXPECT_EQ(corner, std::to_string(i));
      const auto& c = frame.true_corners_px[i];
      if (c) {
        EXPECT_EQ(std::stod(x), c->x());
        EXPECT_EQ(std::stod(y), c->y());
      } else {
        EXPECT_TRUE(x.empty() && y.empty()) << csv[row];
      }
    }
  }
  EXPECT_EQ(row, csv.size());
  EXPECT_TRUE(rig::approx_equal(rig::RigCalibration::load_file(report.truth_rig), truth, 1e-15));
}

TEST(CalibrationBenches, TheShippedSimulatorRigIsTheSimulatedOne) {
  const rig::RigCalibration shipped =
      rig::RigCalibration::load_file(thermolio::test::source_path("deploy/config/sim-rig.yaml"));
  EXPECT_TRUE(rig::approx_equal(shipped, simulated_rig(SimOptions{}), 1e-15))
      << "regenerate deploy/config/sim-rig.yaml: thermolio-sim checkerboard-views --views 1 --out DIR writes "
         "it to "
         "DIR/truth/rig.yaml";
}

}  // namespace
}  // namespace thermolio::sim
