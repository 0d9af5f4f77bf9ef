// The whole radiometric procedure on the simulated blackbody bench (sim::BlackbodyRig through the camera's
// true response, NETD 35 mK), scored against the imager's truth model: the paper's set points 30..50 C with
// 32/38/48 left out read within 0.1 C; the effective band fitted over -10..70 C holds within 0.15 C over that
// range, where the nominal fit does not. A small image keeps it fast; the ROI still averages ~11 000 pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/calib/radiometric/BlackbodyMeasurement.hpp"
#include "common/calib/radiometric/EffectiveBandFit.hpp"
#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/calib/radiometric/TruthComparison.hpp"
#include "sim/calib/blackbody/BlackbodyRig.hpp"

namespace thermolio::calib {
namespace {

sim::BlackbodyRigConfig small_bench() {
  sim::BlackbodyRigConfig c;
  c.imager.width_px = 160;
  c.imager.height_px = 128;
  c.imager.netd_mk = 35.0;
  c.imager.seed = 11;
  c.frame_interval_s = 10.0;
  c.dwell_s = 600.0;
  c.time_constant_s = 60.0;
  return c;
}

BlackbodyMeasurementResult measure(sim::BlackbodyRig& bench, const std::vector<double>& set_points,
                                   const std::vector<double>& validation) {
  BlackbodyMeasurement m(BlackbodyMeasurementConfig{});
  for (double t : set_points) {
    sim::BlackbodyDwell d = bench.dwell(t);
    SetPointCapture c;
    c.reference_temperature_c = t;
    c.validation = std::find(validation.begin(), validation.end(), t) != validation.end();
    for (const auto& f : d.truth) c.times_s.push_back(f.time_s);
    c.frames = std::move(d.frames);
    m.add(std::move(c));
  }
  return m.finish(BlackbodySource{bench.config().source_emissivity, bench.config().ambient_temperature_c});
}

std::vector<double> range(double from, double step, double to) {
  std::vector<double> v;
  for (double t = from; t <= to + 1e-9; t += step) v.push_back(t);
  return v;
}

TEST(BlackbodyBench, DeterministicWithASettlingTransient) {
  sim::BlackbodyRigConfig c = small_bench();
  c.dwell_s = 60.0;
  sim::BlackbodyRig a(c), b(c);
  const auto da = a.dwell(40.0), db = b.dwell(40.0);
  ASSERT_EQ(da.frames.size(), 6u);
  for (std::size_t i = 0; i < da.frames.size(); ++i) EXPECT_EQ(cv::norm(da.frames[i], db.frames[i], cv::NORM_INF), 0.0);
  // First order from the ambient (22 C): after 10 s the source is at 40 - 18 exp(-1/6).
  EXPECT_NEAR(da.truth.front().source_temperature_c, 40.0 - 18.0 * std::exp(-10.0 / 60.0), 1e-9);
  EXPECT_NEAR(da.truth.back().source_temperature_c, 40.0 - 18.0 * std::exp(-1.0), 1e-9);
  // The source is where the bench put it, the background at ambient.
  const cv::Rect s = a.source_px();
  EXPECT_GT(da.frames.back()(s.y + s.height / 2, s.x + s.width / 2), da.frames.back()(2, 2) + 500);
}

TEST(BlackbodyBench, PaperSetPointsReadWithinATenthOfADegree) {
  sim::BlackbodyRig bench(small_bench());
  const std::vector<double> validation{32, 38, 48};
  const BlackbodyMeasurementResult r = measure(bench, range(30, 2, 50), validation);
  ASSERT_TRUE(r.all_settled) << r.verdict;
  // The located source is the bench's, the ROI its central 85 %.
  EXPECT_EQ(r.roi.source_bounds_px, bench.source_px());
  EXPECT_GE(r.roi.roi_fraction_of_source, 0.8);
  for (const SetPointMeasurement& m : r.set_points) {
    // Early frames are rejected: with a 2 K step (8 K from ambient for the first) and tau 60 s, the rate
    // 2 K / 60 s exp(-t / 60 s) falls below 0.5 mK/s after 250 s.
    EXPECT_GT(m.frames - m.settled_frames, 15u) << m.reference_temperature_c;
    EXPECT_LT(m.max_settled_drift_mk_per_s, 0.5);
    // The measured spatial noise is the camera's NETD.
    EXPECT_NEAR(1e3 * m.spatial_std_dn / m.dn_per_kelvin, 35.0, 4.0) << m.reference_temperature_c;
  }
  const LinearBandFit fit = fit_linear_band(r.samples(), BlackbodySource{0.98, 22.0}, radiometry::RadiometricParameters{});
  EXPECT_EQ(fit.evaluation.validation_count, 3u);
  EXPECT_LE(fit.evaluation.max_abs_error_validation_c, 0.1);
  EXPECT_LE(fit.evaluation.max_abs_error_fit_c, 0.1);
  const auto truth = [&](double t) { return bench.imager().truth_model().dn_from_temperature_c(t); };
  const TruthComparison inside = compare_with_truth(fit.parameters, truth, 30, 50, 0.5, "");
  EXPECT_LE(inside.max_abs_error_c, 0.1);
  std::printf("  30..50 C: validation max |dT| %.4f C, against the truth %.4f C; K %.3f B %.2f\n",
              fit.evaluation.max_abs_error_validation_c, inside.max_abs_error_c, fit.parameters.gain_k,
              fit.parameters.offset_b);

  // The wide range on the same bench (it goes on from 50 C).
  const BlackbodyMeasurementResult w = measure(bench, range(-10, 5, 70), {-5, 25, 55});
  ASSERT_TRUE(w.all_settled) << w.verdict;
  const EffectiveBandFit wide = fit_effective_band(w.samples(), BlackbodySource{0.98, 22.0}, radiometry::RadiometricParameters{});
  ASSERT_TRUE(wide.converged) << wide.verdict;
  EXPECT_LE(wide.evaluation.max_abs_error_c, 0.15);
  const TruthComparison wide_truth = compare_with_truth(wide.parameters, truth, -10, 70, 0.5, "");
  EXPECT_LE(wide_truth.max_abs_error_c, 0.15);
  const TruthComparison band_outside = compare_with_truth(fit.parameters, truth, -10, 70, 0.5, "");
  EXPECT_GT(band_outside.max_abs_error_c, 0.15);
  std::printf("  -10..70 C: effective band %.3f-%.3f um max |dT| %.4f C (set points %.4f C); the 30..50 C fit %.4f C\n",
              wide.parameters.band_min_um, wide.parameters.band_max_um, wide_truth.max_abs_error_c,
              wide.evaluation.max_abs_error_c, band_outside.max_abs_error_c);
}

TEST(BlackbodyBench, SetPointAtRoomTemperatureBorrowsTheRoi) {
  // At 22 C the source looks like the room: it cannot be located and takes the next set point's ROI.
  sim::BlackbodyRigConfig c = small_bench();
  c.dwell_s = 300.0;
  c.time_constant_s = 20.0;
  sim::BlackbodyRig bench(c);
  const BlackbodyMeasurementResult r = measure(bench, {22.0, 40.0}, {});
  ASSERT_EQ(r.set_points.size(), 2u);
  EXPECT_EQ(r.set_points[0].reference_temperature_c, 22.0);
  EXPECT_EQ(r.roi.source_bounds_px, bench.source_px());
  EXPECT_TRUE(r.all_settled) << r.verdict;
}

TEST(BlackbodyBench, TooShortADwellIsRefused) {
  sim::BlackbodyRigConfig c = small_bench();
  c.dwell_s = 100.0;
  sim::BlackbodyRig bench(c);
  const BlackbodyMeasurementResult r = measure(bench, {30.0, 50.0}, {});
  EXPECT_FALSE(r.all_settled);
  EXPECT_NE(r.verdict.find("did not settle"), std::string::npos) << r.verdict;
}

TEST(BlackbodyBench, BadConfigNamesTheField) {
  sim::BlackbodyRigConfig c = small_bench();
  c.time_constant_s = 0;
  try {
    sim::BlackbodyRig bench(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("time_constant_s"), std::string::npos);
  }
  sim::BlackbodyRig bench(small_bench());
  EXPECT_THROW(bench.dwell(1000.0), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
