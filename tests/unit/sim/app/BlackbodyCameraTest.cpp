// thermolio-sim's blackbody camera (sim/app BlackbodyCamera): BlackbodyRig stepped one frame period at a time
// follows the continuous first-order transient of the schedule exactly (closed form), a set point on the
// frame grid acts from its start_s, and live-style requests (a later instant catches up, an earlier one gets
// the last frame again) keep the source on the same trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/app/BlackbodyCamera.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::sim {
namespace {

ThermalImagerConfig small_imager() {
  ThermalImagerConfig c;
  c.width_px = 64;
  c.height_px = 48;
  c.seed = 5;
  return c;
}

BlackbodyOptions two_set_points() {
  BlackbodyOptions o;
  o.set_points_c = {30.0, 40.0};
  o.dwell_s = 2.0;
  o.time_constant_s = 0.5;
  return o;
}

// The continuous transient: from the ambient at power-up (one period before t = 0) towards 30 C, then from
// wherever it is at 2 s towards 40 C.
double closed_form_c(double t, double period_s) {
  const double tau = 0.5, ambient = 22.0;
  const auto first = [&](double s) { return 30.0 + (ambient - 30.0) * std::exp(-(s + period_s) / tau); };
  if (t < 2.0) return first(t);
  return 40.0 + (first(2.0) - 40.0) * std::exp(-(t - 2.0) / tau);
}

TEST(BlackbodyCamera, FollowsTheScheduleTransientInClosedForm) {
  const double period = 0.1;
  BlackbodyCamera camera(two_set_points(), small_imager(), period);
  std::vector<std::uint16_t> pixels(64 * 48);
  for (int k = 0; k < 40; ++k) {
    const double t = k * period;
    camera.render(t, pixels);
    EXPECT_NEAR(camera.source_temperature_c(), closed_form_c(t, period), 1e-9) << "t " << t;
  }
  // The source is in the middle of the view, the room around it.
  const cv::Rect s = camera.rig().source_px();
  EXPECT_GT(pixels[(s.y + s.height / 2) * 64 + s.x + s.width / 2], pixels[2 * 64 + 2] + 1000);
}

TEST(BlackbodyCamera, LiveRequestsCatchUpAndRepeat) {
  const double period = 0.1;
  BlackbodyCamera a(two_set_points(), small_imager(), period), b(two_set_points(), small_imager(), period);
  std::vector<std::uint16_t> pa(64 * 48), pb(64 * 48), again(64 * 48);
  // a: every frame; b: nobody streams for a while, then a request at 2.5 s (and one just before it, late).
  for (int k = 0; k <= 25; ++k) a.render(k * period, pa);
  b.render(0.0, pb);
  b.render(2.5, pb);
  EXPECT_NEAR(b.source_temperature_c(), closed_form_c(2.5, period), 1e-9);
  EXPECT_EQ(pa, pb);  // the same frames in between were rendered: the same noise stream, the same frame
  b.render(2.45, again);
  EXPECT_EQ(again, pb);
  EXPECT_THROW(b.render(-1.0, again), std::invalid_argument);
  std::vector<std::uint16_t> wrong(10);
  EXPECT_THROW(b.render(3.0, wrong), std::invalid_argument);
}

TEST(BlackbodyCamera, BadOptionsAreRefusedByName) {
  BlackbodyOptions o = two_set_points();
  o.time_constant_s = 0;
  test::expect_throw_naming([&] { BlackbodyCamera c(o, small_imager(), 0.1); },
                            "--blackbody-time-constant-s");
  o = two_set_points();
  o.set_points_c = {30.0, 250.0};
  EXPECT_THROW(BlackbodyCamera(o, small_imager(), 0.1), std::invalid_argument);
  o = two_set_points();
  ThermalImagerConfig narrow = small_imager();
  narrow.table.max_temperature_c = 35.0;  // an imager whose table ends below the 40 C set point
  EXPECT_THROW(BlackbodyCamera(o, narrow, 0.1), std::invalid_argument);
  EXPECT_THROW(BlackbodyCamera(two_set_points(), small_imager(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::sim
