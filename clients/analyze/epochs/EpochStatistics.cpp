#include "clients/analyze/epochs/EpochStatistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace thermolio::analyze::epochs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double sorted_percentile(const std::vector<double>& sorted, double pct) {
  const double rank = pct / 100.0 * double(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  if (lo + 1 >= sorted.size()) return sorted[lo];
  return sorted[lo] + (rank - double(lo)) * (sorted[lo + 1] - sorted[lo]);
}

// Per class (and "all") the values of one quantity, to summarise at the end.
struct ClassValues {
  std::vector<double> all;
  std::array<std::vector<double>, segment::kSurfaceClassCount> by_class;

  void add(const std::optional<segment::SurfaceClass>& c, double v) {
    all.push_back(v);
    if (c) by_class[static_cast<std::size_t>(*c)].push_back(v);
  }
  const std::vector<double>& of(const std::optional<segment::SurfaceClass>& c) const {
    return c ? by_class[static_cast<std::size_t>(*c)] : all;
  }
};

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double sum = 0;
  for (const double x : v) sum += x;
  return sum / double(v.size());
}

}  // namespace

ValueSummary summarize_values(std::vector<double> values) {
  ValueSummary s;
  s.count = values.size();
  if (values.empty()) {
    s.mean = s.median = s.rms = s.stddev = s.min = s.max = s.p5 = s.p95 = kNaN;
    return s;
  }
  std::sort(values.begin(), values.end());
  double sum = 0, sum_sq = 0;
  for (const double v : values) {
    sum += v;
    sum_sq += v * v;
  }
  const double n = double(values.size());
  s.mean = sum / n;
  s.rms = std::sqrt(sum_sq / n);
  double dev_sq = 0;  // a second pass: sum_sq / n - mean^2 cancels badly for a mean far from 0
  for (const double v : values) dev_sq += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(dev_sq / n);
  s.min = values.front();
  s.max = values.back();
  s.median = sorted_percentile(values, 50);
  s.p5 = sorted_percentile(values, 5);
  s.p95 = sorted_percentile(values, 95);
  return s;
}

std::string_view class_label(const std::optional<segment::SurfaceClass>& surface_class) {
  return surface_class ? segment::surface_class_name(*surface_class) : std::string_view("all");
}

PairComparison compare_pair(const EpochCells& cells, std::size_t earlier, std::size_t later,
                            std::size_t min_class_cells) {
  if (earlier >= cells.epochs || later >= cells.epochs || earlier == later)
    throw std::invalid_argument("compare_pair: epochs " + std::to_string(earlier) + " and " +
                                std::to_string(later) + " of " + std::to_string(cells.epochs));
  PairComparison p;
  p.earlier = earlier;
  p.later = later;
  ClassValues delta, before, after;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!cells.seen(c, earlier) || !cells.seen(c, later)) continue;
    const double a = cells.temperature(c, earlier), b = cells.temperature(c, later);
    p.cells.push_back(static_cast<uint32_t>(c));
    p.delta_c.push_back(static_cast<float>(b - a));
    delta.add(cells.surface_class[c], b - a);
    before.add(cells.surface_class[c], a);
    after.add(cells.surface_class[c], b);
  }
  const auto summary = [&](const std::optional<segment::SurfaceClass>& c) {
    return ClassDelta{c, summarize_values(delta.of(c)), mean_of(before.of(c)), mean_of(after.of(c))};
  };
  p.all = summary(std::nullopt);
  for (std::size_t k = 0; k < segment::kSurfaceClassCount; ++k) {
    const auto c = static_cast<segment::SurfaceClass>(k);
    if (delta.of(c).size() >= std::max<std::size_t>(1, min_class_cells)) p.classes.push_back(summary(c));
  }
  return p;
}

EpochCurves class_curves(const EpochCells& cells, std::size_t min_class_cells) {
  EpochCurves out;
  const auto seen_by_all = [&](std::size_t c) {
    for (std::size_t e = 0; e < cells.epochs; ++e)
      if (!cells.seen(c, e)) return false;
    return true;
  };
  std::vector<uint8_t> in_curves(cells.size(), 0);
  for (std::size_t c = 0; c < cells.size(); ++c) in_curves[c] = seen_by_all(c) ? 1 : 0;
  out.cells = static_cast<std::size_t>(std::count(in_curves.begin(), in_curves.end(), uint8_t{1}));
  out.common_to_all = out.cells > 0;
  std::vector<ClassValues> per_epoch(cells.epochs);
  // Class sizes over the cells of the curves: counted once, not per epoch, when the cells are common.
  std::array<std::size_t, segment::kSurfaceClassCount> class_cells{};
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (out.common_to_all && !in_curves[c]) continue;
    bool counted = false;
    for (std::size_t e = 0; e < cells.epochs; ++e) {
      if (!cells.seen(c, e)) continue;
      per_epoch[e].add(cells.surface_class[c], cells.temperature(c, e));
      if (!counted && cells.surface_class[c])
        ++class_cells[static_cast<std::size_t>(*cells.surface_class[c])];
      counted = true;
    }
  }
  const auto curve = [&](const std::optional<segment::SurfaceClass>& c) {
    ClassCurve k{c, {}};
    for (const ClassValues& values : per_epoch) k.temperature_c.push_back(summarize_values(values.of(c)));
    return k;
  };
  out.curves.push_back(curve(std::nullopt));
  for (std::size_t k = 0; k < segment::kSurfaceClassCount; ++k)
    if (class_cells[k] >= std::max<std::size_t>(1, min_class_cells))
      out.curves.push_back(curve(static_cast<segment::SurfaceClass>(k)));
  return out;
}

}  // namespace thermolio::analyze::epochs
