// The plot is a PNG of the configured size, and an unwritable path is a clear error.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/calib/radiometric/CalibrationPlot.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::calib {
namespace {

CalibrationPlotInput input() {
  CalibrationPlotInput in;
  in.title = "test";
  in.parameters.gain_k = 150;
  in.parameters.offset_b = -150;
  for (double t : {30.0, 40.0, 50.0}) {
    SampleResult s;
    s.temperature_c = t;
    s.radiance_w_m2_sr = 40 + t;
    s.dn = 150 * s.radiance_w_m2_sr - 150;
    s.error_c = 0.01 * (t - 40);
    s.validation = t == 40.0;
    in.evaluation.samples.push_back(s);
  }
  in.curves.push_back({"truth", {30, 40, 50}, {0.0, 0.02, -0.01}});
  return in;
}

TEST(CalibrationPlot, WritesAPngOfTheConfiguredSize) {
  const test::ScratchDir scratch("thermolio-calib-radiometric-plot");
  const auto path = scratch / "plot.png";
  CalibrationPlotConfig c;
  c.width_px = 900;
  c.height_px = 400;
  write_calibration_plot(path.string(), input(), c);
  const cv::Mat img = cv::imread(path.string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 900);
  EXPECT_EQ(img.rows, 400);
  // Something was drawn: not all white.
  EXPECT_LT(cv::mean(img)[0], 254.0);
}

TEST(CalibrationPlot, RefusesBadInputAndPaths) {
  EXPECT_THROW(write_calibration_plot("/nonexistent-dir/x.png", input()), std::runtime_error);
  EXPECT_THROW(write_calibration_plot("/tmp/x.png", CalibrationPlotInput{}), std::invalid_argument);
  CalibrationPlotConfig c;
  c.width_px = 10;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
