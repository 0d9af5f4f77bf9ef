// The plot: a PNG that OpenCV decodes at the asked size, with both trajectories' colours in it along a
// track (far more pixels than the legend's swatches hold), and errors for sizes and paths it cannot do.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "clients/analyze/trajectory/TrajectoryPlot.hpp"
#include "tests/unit/clients/analyze/trajectory/TestTrajectories.hpp"

namespace thermolio::analyze {
namespace {

using test::kEpochNs;

class TrajectoryPlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("analyze_plot_" + std::to_string(::getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    const Trajectory truth = test::sample(test::lissajous, kEpochNs, 5'000'000, 60'000'000'000);
    Trajectory estimate = test::sample(test::lissajous, kEpochNs, 100'000'000, 60'000'000'000);
    // A drift that grows to 1.5 m, so the tracks separate in the picture.
    for (auto& p : estimate) p.position_m.x() += 0.025 * static_cast<double>(p.stamp_ns - kEpochNs) * 1e-9;
    ev_ = evaluate_trajectory(estimate, truth, EvaluationConfig{}, "est", "truth");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Pixels within a few levels of `bgr` in every channel (anti-aliased edges are blends).
  static int count_colour(const cv::Mat& img, const std::array<uint8_t, 3>& bgr, int x_end = -1) {
    int n = 0;
    for (int y = 0; y < img.rows; ++y) {
      for (int x = 0; x < (x_end < 0 ? img.cols : x_end); ++x) {
        const auto c = img.at<cv::Vec3b>(y, x);
        if (std::abs(c[0] - bgr[0]) <= 6 && std::abs(c[1] - bgr[1]) <= 6 && std::abs(c[2] - bgr[2]) <= 6) ++n;
      }
    }
    return n;
  }

  std::filesystem::path dir_;
  TrajectoryEvaluation ev_;
};

TEST_F(TrajectoryPlotTest, PngDecodesAtTheAskedSizeWithBothTracks) {
  for (const auto& [w, h] : {std::pair{1600, 900}, std::pair{800, 450}}) {
    const std::string path = (dir_ / ("plot_" + std::to_string(w) + ".png")).string();
    write_trajectory_plot(path, ev_, TrajectoryPlotConfig{.width_px = w, .height_px = h, .label = "walk"});
    const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << path;
    EXPECT_EQ(img.cols, w);
    EXPECT_EQ(img.rows, h);
    // A legend swatch is ~40x3 px; the tracks cross both panels.
    const int minimum = w * 3 / 2;
    EXPECT_GT(count_colour(img, kTruthColourBgr), minimum) << w;
    EXPECT_GT(count_colour(img, kEstimateColourBgr), minimum) << w;
  }
}

TEST_F(TrajectoryPlotTest, ColouredByErrorReplacesTheEstimateColour) {
  const auto render = [&](bool by_error) {
    TrajectoryPlotConfig config;
    config.colour_by_error = by_error;
    const std::string path = (dir_ / (by_error ? "error.png" : "plain.png")).string();
    write_trajectory_plot(path, ev_, config);
    return cv::imread(path, cv::IMREAD_COLOR);
  };
  const cv::Mat plain = render(false), by_error = render(true);
  ASSERT_FALSE(plain.empty());
  ASSERT_FALSE(by_error.empty());
  EXPECT_GT(count_colour(by_error, kTruthColourBgr), 2400);
  // The turbo map passes near the estimate's red, so "far fewer", not none.
  EXPECT_LT(count_colour(by_error, kEstimateColourBgr), count_colour(plain, kEstimateColourBgr) / 4);
}

TEST_F(TrajectoryPlotTest, ARunawayEstimateLeavesTheTruthReadable) {
  // A diverged run: the second half of the estimate 10^7 m away. The truth must still be drawn as a track.
  const Trajectory truth = test::sample(test::lissajous, kEpochNs, 5'000'000, 60'000'000'000);
  Trajectory estimate = test::sample(test::lissajous, kEpochNs, 100'000'000, 60'000'000'000);
  for (std::size_t i = estimate.size() / 2; i < estimate.size(); ++i) estimate[i].position_m.x() += 1e7;
  const TrajectoryEvaluation ev = evaluate_trajectory(estimate, truth, EvaluationConfig{}, "est", "truth");
  const std::string path = (dir_ / "runaway.png").string();
  write_trajectory_plot(path, ev, TrajectoryPlotConfig{});
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  // In the top view (the left half; the side view's along-track axis is the truth's own).
  EXPECT_GT(count_colour(img, kTruthColourBgr, img.cols / 2), 1600);
}

TEST_F(TrajectoryPlotTest, BadSizeAndUnwritablePathAreErrorsNamingThePath) {
  TrajectoryPlotConfig tiny;
  tiny.width_px = 10;
  const std::string small = (dir_ / "a.png").string();
  try {
    write_trajectory_plot(small, ev_, tiny);
    ADD_FAILURE() << "no error for a plot 10 px wide";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(small + ": plot.width_px"), std::string::npos) << e.what();
  }
  const std::string unwritable = (dir_ / "no_such_folder" / "plot.png").string();
  try {
    write_trajectory_plot(unwritable, ev_, TrajectoryPlotConfig{});
    ADD_FAILURE() << "no error for " << unwritable;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace thermolio::analyze
