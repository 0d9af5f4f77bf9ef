// The K/B fit of DN = K L(T) + B against an independent least-squares solve (OpenCV's SVD) and against the
// known line it was generated from; residuals in DN and kelvin; refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <random>
#include <stdexcept>
#include <string>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/GainOffsetFit.hpp"
#include "common/radiometry/Planck.hpp"
#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::radiometry {
namespace {

const SpectralResponse kBand = SpectralResponse::rectangular(8.0, 14.0);

std::vector<CalibrationPoint> exact_points(double k, double b, double from_c, double to_c, double step_c) {
  std::vector<CalibrationPoint> points;
  for (double t = from_c; t <= to_c + 1e-9; t += step_c) {
    points.push_back({t, k * band_radiance_w_m2_sr(kBand, kelvin_from_celsius(t)) + b});
  }
  return points;
}

TEST(GainOffsetFit, RecoversTheLineItWasMadeFrom) {
  // The paper's procedure: 30..50 C in 2 C steps.
  const GainOffsetFit fit = fit_gain_offset(exact_points(250.0, 2000.0, 30, 50, 2), kBand);
  EXPECT_NEAR(fit.gain_k, 250.0, 1e-9);
  EXPECT_NEAR(fit.offset_b, 2000.0, 1e-7);
  EXPECT_LT(fit.rms_residual_dn, 1e-8);
  EXPECT_LT(fit.max_abs_residual_k, 1e-9);
  EXPECT_EQ(fit.residual_dn.size(), 11u);
}

TEST(GainOffsetFit, EqualsAnIndependentLeastSquaresSolve) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 7.0);  // NETD 35 mK is ~7 DN here
  std::vector<CalibrationPoint> points = exact_points(250.0, 2000.0, -10, 70, 5);
  for (CalibrationPoint& p : points) p.dn += noise(rng);
  const GainOffsetFit fit = fit_gain_offset(points, kBand);
  cv::Mat a(int(points.size()), 2, CV_64F), y(int(points.size()), 1, CV_64F), x;
  for (int i = 0; i < a.rows; ++i) {
    a.at<double>(i, 0) = band_radiance_w_m2_sr(kBand, kelvin_from_celsius(points[i].temperature_c));
    a.at<double>(i, 1) = 1.0;
    y.at<double>(i, 0) = points[i].dn;
  }
  ASSERT_TRUE(cv::solve(a, y, x, cv::DECOMP_SVD));
  EXPECT_NEAR(fit.gain_k, x.at<double>(0), 1e-9 * x.at<double>(0));
  EXPECT_NEAR(fit.offset_b, x.at<double>(1), 1e-7);
  // Residuals sum to zero (a fitted intercept) and the kelvin residual is the DN one over the slope.
  double sum = 0;
  for (double r : fit.residual_dn) sum += r;
  EXPECT_NEAR(sum, 0.0, 1e-6);
  const RadiometricModel model(fit.gain_k, fit.offset_b, kBand);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(fit.residual_k[i], model.temperature_from_dn(points[i].dn) - points[i].temperature_c, 1e-6) << i;
    EXPECT_NEAR(fit.residual_k[i], fit.residual_dn[i] / model.dn_per_kelvin(points[i].temperature_c), 1e-4) << i;
  }
}

TEST(GainOffsetFit, RefusesWhatCannotBeFitted) {
  auto message = [](const std::vector<CalibrationPoint>& points) {
    try {
      (void)fit_gain_offset(points, kBand);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{30, 9000}}).find("at least 2"), std::string::npos);
  EXPECT_NE(message({{30, 9000}, {30, 9010}}).find("same temperature"), std::string::npos);
  EXPECT_NE(message({{30, 9000}, {40, 8000}}).find("does not rise"), std::string::npos);
  EXPECT_NE(message({{30, 9000}, {std::nan(""), 9500}}).find("point 1"), std::string::npos);
}

TEST(RadiometricModel, AMeasuredResponseInTheParametersIsUsed) {
  RadiometricParameters p;
  p.gain_k = 250.0;
  p.offset_b = 2000.0;
  p.response_wavelengths_um = {7.5, 8.5, 13.0, 14.5};
  p.response_relative = {0.0, 1.0, 0.8, 0.0};
  const RadiometricModel model(p);
  const SpectralResponse curve = SpectralResponse::tabulated(p.response_wavelengths_um, p.response_relative);
  for (double t : {-20.0, 25.0, 90.0}) {
    EXPECT_NEAR(model.dn_from_temperature_c(t),
                250.0 * band_radiance_w_m2_sr(curve, kelvin_from_celsius(t)) + 2000.0, 1e-7) << t;
  }
  p.response_relative = {0.0, 1.0, -0.8, 0.0};
  EXPECT_THROW(RadiometricModel{p}, std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::radiometry
