#pragma once
// What the epochs' cells say: per pair of epochs the temperature change of the cells both saw (dT = later
// minus earlier), overall and per structural class; per class the spread of the cells' temperatures at each
// epoch, over the cells every epoch saw (the curves over the day). Pure computation over EpochCells.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "clients/analyze/epochs/EpochGrid.hpp"

namespace thermolio::analyze::epochs {

// Summary of a list of values (degC). Everything NaN when count == 0. Percentiles interpolate linearly
// between order statistics (numpy.percentile's default).
struct ValueSummary {
  std::size_t count = 0;
  double mean = 0, median = 0, rms = 0, stddev = 0, min = 0, max = 0, p5 = 0, p95 = 0;
};
ValueSummary summarize_values(std::vector<double> values);

// The name a class goes by in reports: the class's name (SurfaceClass.hpp), "all" for nullopt (every cell).
std::string_view class_label(const std::optional<segment::SurfaceClass>& surface_class);

struct ClassDelta {
  std::optional<segment::SurfaceClass> surface_class;  // nullopt: every compared cell
  ValueSummary delta_c;                                // later - earlier
  double earlier_mean_c = 0, later_mean_c = 0;         // mean temperatures of those cells
};

struct PairComparison {
  std::size_t earlier = 0, later = 0;  // epoch indices
  std::vector<uint32_t> cells;         // the cells both epochs saw, in EpochCells order
  std::vector<float> delta_c;          // per compared cell, later - earlier
  ClassDelta all;                      // every compared cell
  std::vector<ClassDelta> classes;     // classes with at least min_class_cells compared cells, in class order
};

PairComparison compare_pair(const EpochCells& cells, std::size_t earlier, std::size_t later,
                            std::size_t min_class_cells);

struct ClassCurve {
  std::optional<segment::SurfaceClass> surface_class;  // nullopt: every cell of the curves
  std::vector<ValueSummary> temperature_c;             // per epoch, over the curve's cells
};

struct EpochCurves {
  // Whether the curves are over the cells every epoch saw (the same surface at every time), or, when no
  // cell was seen by all, over each epoch's own cells.
  bool common_to_all = true;
  std::size_t cells = 0;           // cells every epoch saw
  std::vector<ClassCurve> curves;  // "all" first, then the classes with at least min_class_cells cells
};

EpochCurves class_curves(const EpochCells& cells, std::size_t min_class_cells);

}  // namespace thermolio::analyze::epochs
