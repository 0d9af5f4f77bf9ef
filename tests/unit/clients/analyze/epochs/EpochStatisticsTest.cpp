// The dT statistics and the curves per class over hand-made cells: values whose mean, median, RMS and
// percentiles are known, classes with and without enough cells, epochs that do and do not share cells.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "clients/analyze/epochs/EpochStatistics.hpp"

namespace thermolio::analyze::epochs {
namespace {

using segment::SurfaceClass;
constexpr float kUnseen = std::numeric_limits<float>::quiet_NaN();

// Cells with the given per-epoch temperatures (row per cell) and classes.
EpochCells make_cells(const std::vector<std::vector<float>>& temperatures,
                      const std::vector<std::optional<SurfaceClass>>& classes) {
  EpochCells c;
  c.epochs = temperatures.front().size();
  c.cell_size_m = 0.05;
  for (std::size_t i = 0; i < temperatures.size(); ++i) {
    c.key.push_back({static_cast<int32_t>(i), 0, 0});
    c.position_m.emplace_back(0.05f * float(i), 0.f, 0.f);
    for (const float t : temperatures[i]) {
      c.temperature_c.push_back(t);
      c.voxels.push_back(std::isnan(t) ? 0u : 4u);
    }
    c.surface_class.push_back(classes[i]);
  }
  return c;
}

TEST(EpochStatistics, SummarizesValuesAsNumpyWould) {
  const ValueSummary s = summarize_values({5, 1, 4, 2, 3});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3);
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(11.0));  // (1 + 4 + 9 + 16 + 25) / 5
  EXPECT_DOUBLE_EQ(s.stddev, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 5);
  EXPECT_NEAR(s.p5, 1.2, 1e-12);  // numpy.percentile([1..5], 5)
  EXPECT_NEAR(s.p95, 4.8, 1e-12);
  const ValueSummary even = summarize_values({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  const ValueSummary none = summarize_values({});
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.p95));
  // A mean far from zero does not lose its spread.
  EXPECT_NEAR(summarize_values({1e6 + 1, 1e6 - 1}).stddev, 1.0, 1e-9);
}

TEST(EpochStatistics, ComparesThePairOverTheCellsBothSawAndPerClass) {
  // Epochs 0, 1, 2; walls warm by 2, the window by 5, the ground cools by 1; a cell epoch 1 did not see.
  const EpochCells cells =
      make_cells({{10, 12, 11},
                  {11, 13, 12},
                  {12, 14, 13},
                  {20, 25, 21},
                  {15, 14, 15},
                  {16, 15, 16},
                  {30, kUnseen, 30},
                  {7, 6, 7}},
                 {SurfaceClass::kWall, SurfaceClass::kWall, SurfaceClass::kWall, SurfaceClass::kWindow,
                  SurfaceClass::kGround, SurfaceClass::kGround, SurfaceClass::kWall, std::nullopt});
  const PairComparison p = compare_pair(cells, 0, 1, 2);
  EXPECT_EQ(p.earlier, 0u);
  EXPECT_EQ(p.later, 1u);
  EXPECT_EQ(p.cells, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 7}));
  ASSERT_EQ(p.delta_c.size(), 7u);
  EXPECT_FLOAT_EQ(p.delta_c[3], 5.0f);
  EXPECT_NEAR(p.all.delta_c.mean, (2 + 2 + 2 + 5 - 1 - 1 - 1) / 7.0, 1e-9);
  EXPECT_NEAR(p.all.delta_c.median, 2.0, 1e-9);
  EXPECT_NEAR(p.all.earlier_mean_c, (10 + 11 + 12 + 20 + 15 + 16 + 7) / 7.0, 1e-9);
  // The window has one cell, below the two asked for; an unclassified cell counts in "all" only.
  ASSERT_EQ(p.classes.size(), 2u);
  EXPECT_EQ(p.classes[0].surface_class, SurfaceClass::kGround);
  EXPECT_NEAR(p.classes[0].delta_c.mean, -1.0, 1e-9);
  EXPECT_EQ(p.classes[0].delta_c.count, 2u);
  EXPECT_EQ(p.classes[1].surface_class, SurfaceClass::kWall);
  EXPECT_NEAR(p.classes[1].delta_c.mean, 2.0, 1e-9);
  EXPECT_NEAR(p.classes[1].delta_c.rms, 2.0, 1e-9);
  EXPECT_NEAR(p.classes[1].earlier_mean_c, 11.0, 1e-9);
  EXPECT_NEAR(p.classes[1].later_mean_c, 13.0, 1e-9);
  EXPECT_EQ(compare_pair(cells, 0, 1, 1).classes.size(), 3u);
  // Epochs 0 and 2 both saw the cell epoch 1 missed.
  EXPECT_EQ(compare_pair(cells, 0, 2, 1).cells.size(), 8u);
  EXPECT_THROW(compare_pair(cells, 1, 1, 1), std::invalid_argument);
  EXPECT_THROW(compare_pair(cells, 0, 3, 1), std::invalid_argument);
}

TEST(EpochStatistics, CurvesAreOverTheCellsEveryEpochSaw) {
  const EpochCells cells =
      make_cells({{10, 12, 11}, {14, 16, 15}, {20, 25, 21}, {30, kUnseen, 30}},
                 {SurfaceClass::kWall, SurfaceClass::kWall, SurfaceClass::kWindow, SurfaceClass::kWall});
  const EpochCurves curves = class_curves(cells, 1);
  EXPECT_TRUE(curves.common_to_all);
  EXPECT_EQ(curves.cells, 3u);
  ASSERT_EQ(curves.curves.size(), 3u);  // all, wall, window (class order)
  EXPECT_FALSE(curves.curves[0].surface_class.has_value());
  EXPECT_EQ(curves.curves[1].surface_class, SurfaceClass::kWall);
  EXPECT_EQ(curves.curves[2].surface_class, SurfaceClass::kWindow);
  const std::vector<ValueSummary>& wall = curves.curves[1].temperature_c;
  ASSERT_EQ(wall.size(), 3u);
  EXPECT_EQ(wall[0].count, 2u);  // the cell epoch 1 missed is left out of every epoch
  EXPECT_DOUBLE_EQ(wall[0].mean, 12);
  EXPECT_DOUBLE_EQ(wall[1].min, 12);
  EXPECT_DOUBLE_EQ(wall[1].max, 16);
  EXPECT_DOUBLE_EQ(wall[2].mean, 13);
  EXPECT_DOUBLE_EQ(curves.curves[0].temperature_c[1].mean, (12 + 16 + 25) / 3.0);
  // A class with too few cells has no curve.
  EXPECT_EQ(class_curves(cells, 2).curves.size(), 2u);
}

TEST(EpochStatistics, WithoutACellCommonToAllEachEpochsOwnCellsMakeTheCurves) {
  const EpochCells cells = make_cells({{10, kUnseen}, {kUnseen, 20}, {12, kUnseen}},
                                      {SurfaceClass::kWall, SurfaceClass::kWall, SurfaceClass::kWall});
  const EpochCurves curves = class_curves(cells, 1);
  EXPECT_FALSE(curves.common_to_all);
  EXPECT_EQ(curves.cells, 0u);
  ASSERT_EQ(curves.curves.size(), 2u);
  EXPECT_EQ(curves.curves[1].temperature_c[0].count, 2u);
  EXPECT_DOUBLE_EQ(curves.curves[1].temperature_c[0].mean, 11);
  EXPECT_DOUBLE_EQ(curves.curves[1].temperature_c[1].mean, 20);
}

TEST(EpochStatistics, ClassLabels) {
  EXPECT_EQ(class_label(std::nullopt), "all");
  EXPECT_EQ(class_label(SurfaceClass::kWindow), "window");
}

}  // namespace
}  // namespace thermolio::analyze::epochs
