#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "common/mapio/Colormap.hpp"

namespace thermolio::mapio {
namespace {

using Rgb = std::array<uint8_t, 3>;

double luma(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

TEST(Colormap, ParsesNamesAndAliasesAndRejectsOthers) {
  EXPECT_EQ(parse_colormap("iron"), Colormap::kIron);
  EXPECT_EQ(parse_colormap("ironbow"), Colormap::kIron);
  EXPECT_EQ(parse_colormap("rainbow"), Colormap::kRainbow);
  EXPECT_EQ(parse_colormap("grey"), Colormap::kGrey);
  EXPECT_EQ(parse_colormap("gray"), Colormap::kGrey);
  for (Colormap c : {Colormap::kIron, Colormap::kRainbow, Colormap::kGrey}) {
    EXPECT_EQ(parse_colormap(std::string(colormap_name(c))), c);
  }
  try {
    parse_colormap("jet");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'jet'"), std::string::npos) << e.what();
  }
}

TEST(Colormap, AnchorColours) {
  // Ends: every thermography palette runs from black (cold) to white (hot); rainbow from blue to red.
  EXPECT_EQ(colour(Colormap::kIron, 0.0), (Rgb{0, 0, 0}));
  EXPECT_EQ(colour(Colormap::kIron, 1.0), (Rgb{255, 255, 255}));
  EXPECT_EQ(colour(Colormap::kGrey, 0.0), (Rgb{0, 0, 0}));
  EXPECT_EQ(colour(Colormap::kGrey, 1.0), (Rgb{255, 255, 255}));
  EXPECT_EQ(colour(Colormap::kGrey, 0.5), (Rgb{128, 128, 128}));  // 127.5 rounds half away from zero
  EXPECT_EQ(colour(Colormap::kRainbow, 0.0), (Rgb{0, 0, 255}));
  EXPECT_EQ(colour(Colormap::kRainbow, 0.25), (Rgb{0, 255, 255}));
  EXPECT_EQ(colour(Colormap::kRainbow, 0.5), (Rgb{0, 255, 0}));
  EXPECT_EQ(colour(Colormap::kRainbow, 0.75), (Rgb{255, 255, 0}));
  EXPECT_EQ(colour(Colormap::kRainbow, 1.0), (Rgb{255, 0, 0}));
  // Ironbow's character: purple-ish in the cold third (blue > green), orange/yellow in the hot third
  // (red > green > blue).
  const Rgb cold = colour(Colormap::kIron, 0.25);
  EXPECT_GT(cold[2], cold[1]);
  EXPECT_GT(cold[0], cold[1]);
  const Rgb hot = colour(Colormap::kIron, 0.75);
  EXPECT_GT(hot[0], hot[1]);
  EXPECT_GT(hot[1], hot[2]);
}

TEST(Colormap, ClampsAndHandlesNan) {
  for (Colormap c : {Colormap::kIron, Colormap::kRainbow, Colormap::kGrey}) {
    EXPECT_EQ(colour(c, -3.0), colour(c, 0.0));
    EXPECT_EQ(colour(c, 7.0), colour(c, 1.0));
    EXPECT_EQ(colour(c, std::numeric_limits<double>::quiet_NaN()), colour(c, 0.0));
    EXPECT_EQ(colour(c, -std::numeric_limits<double>::infinity()), colour(c, 0.0));
  }
}

TEST(Colormap, LuminanceRisesMonotonicallyForGreyAndIron) {
  for (Colormap c : {Colormap::kGrey, Colormap::kIron}) {
    double previous = -1;
    for (int i = 0; i <= 1000; ++i) {
      const double l = luma(colour(c, i / 1000.0));
      // Per-channel rounding to 8 bits can dent a rising line by < 0.5 luma; anything more is a real dip.
      EXPECT_GE(l, previous - 0.5) << colormap_name(c) << " at t=" << i / 1000.0;
      previous = std::max(previous, l);
    }
    EXPECT_LT(luma(colour(c, 0.25)), luma(colour(c, 0.5)));
    EXPECT_LT(luma(colour(c, 0.5)), luma(colour(c, 0.75)));
  }
}

TEST(Colormap, RangeFraction) {
  EXPECT_DOUBLE_EQ(range_fraction({10, 30}, 15), 0.25);
  EXPECT_DOUBLE_EQ(range_fraction({10, 30}, 0), 0.0);
  EXPECT_DOUBLE_EQ(range_fraction({10, 30}, 99), 1.0);
  EXPECT_DOUBLE_EQ(range_fraction({20, 20}, 99), 0.5);
}

std::vector<fusion::VoxelRecord> with_temperatures(const std::vector<double>& temperatures) {
  std::vector<fusion::VoxelRecord> voxels(temperatures.size());
  for (std::size_t i = 0; i < temperatures.size(); ++i)
    voxels[i].temperature_c = static_cast<float>(temperatures[i]);
  return voxels;
}

TEST(RobustRange, MatchesNumpyLinearPercentiles) {
  // 0, 1, ..., 100 shuffled: numpy.percentile(x, [1, 99]) = [1, 99]; of 0..9: [0.09, 8.91].
  std::vector<double> t;
  for (int i = 0; i <= 100; ++i) t.push_back((i * 37) % 101);
  const auto r = robust_range(with_temperatures(t));
  EXPECT_NEAR(r.min_c, 1.0, 1e-9);
  EXPECT_NEAR(r.max_c, 99.0, 1e-9);
  const auto r10 = robust_range(with_temperatures({9, 3, 0, 7, 1, 8, 2, 6, 4, 5}));
  EXPECT_NEAR(r10.min_c, 0.09, 1e-6);
  EXPECT_NEAR(r10.max_c, 8.91, 1e-6);
  const auto full = robust_range(with_temperatures({9, 3, 0, 7}), 0, 100);
  EXPECT_EQ(full.min_c, 0);
  EXPECT_EQ(full.max_c, 9);
  // numpy.percentile([0, 10, 20, 30], 50) = 15
  const auto median = robust_range(with_temperatures({30, 0, 20, 10}), 50, 50);
  EXPECT_NEAR(median.min_c, 15, 1e-9);
}

TEST(RobustRange, OutliersDoNotStretchTheRange) {
  std::vector<double> t(1000, 20.0);
  for (int i = 0; i < 1000; ++i) t[i] = 20.0 + (i % 100) * 0.1;  // 20 .. 29.9
  t[0] = 900.0;                                                  // a reflection
  t[1] = -200.0;                                                 // sky
  const auto r = robust_range(with_temperatures(t));
  EXPECT_GT(r.min_c, 19.9);
  EXPECT_LT(r.max_c, 30.0);
}

TEST(RobustRange, IgnoresNonFiniteAndHandlesEmpty) {
  auto voxels = with_temperatures({1, 2, 3});
  voxels.push_back({});
  voxels.back().temperature_c = std::numeric_limits<float>::quiet_NaN();
  const auto r = robust_range(voxels, 0, 100);
  EXPECT_EQ(r.min_c, 1);
  EXPECT_EQ(r.max_c, 3);
  const auto empty = robust_range({});
  EXPECT_EQ(empty.min_c, 0);
  EXPECT_EQ(empty.max_c, 0);
}

TEST(RobustRange, RejectsBadPercentiles) {
  const auto v = with_temperatures({1, 2});
  EXPECT_THROW(robust_range(v, 50, 40), std::invalid_argument);
  EXPECT_THROW(robust_range(v, -1, 40), std::invalid_argument);
  EXPECT_THROW(robust_range(v, 1, 101), std::invalid_argument);
  EXPECT_THROW(robust_range(v, std::nan(""), 99), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::mapio
