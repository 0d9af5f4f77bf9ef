#pragma once
// Pairs the points of a decoded cloud with those of the original without trusting the codec: the kd-tree
// method reorders points, so each decoded point is looked up among the originals within a tolerance in
// every attribute at once (a grid on position, then a check of the other columns), and each original may
// be used once. The errors are then measured on the pairs. Shared by the unit tests and bench_codec.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "common/codec/ThermalCloud.hpp"

namespace thermolio::codec::testing {

// Per attribute: largest |decoded - original| (per axis for positions).
struct AttributeErrors {
  double position_m = 0.0;
  double temperature_c = 0.0;
  double intensity = 0.0;
  double time_s = 0.0;
};

struct MatchTolerance {
  double position_m = 0.0;
  double temperature_c = 0.0;
  double intensity = 0.0;
  double time_s = 0.0;
};

struct MatchResult {
  std::size_t unmatched = 0;             // decoded points with no unused original within tolerance
  std::size_t ambiguous = 0;             // decoded points with more than one original within tolerance
  AttributeErrors max_error;             // over the matched pairs
  std::vector<std::size_t> original_of;  // decoded index -> original index (npos when unmatched)
  bool bijective() const { return unmatched == 0; }
};

inline void update_max(double& current, double candidate) { current = std::max(current, candidate); }

// Errors of decoded[i] against original[i] (for the order-keeping method).
inline AttributeErrors errors_by_index(const ThermalCloud& original, const ThermalCloud& decoded) {
  AttributeErrors e;
  const std::size_t n = std::min(original.size(), decoded.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      update_max(e.position_m,
                 std::fabs(double(decoded.position_m[i][c]) - double(original.position_m[i][c])));
    }
    if (original.has_temperature() && decoded.has_temperature()) {
      update_max(e.temperature_c,
                 std::fabs(double(decoded.temperature_c[i]) - double(original.temperature_c[i])));
    }
    if (original.has_intensity() && decoded.has_intensity()) {
      update_max(e.intensity, std::fabs(double(decoded.intensity[i]) - double(original.intensity[i])));
    }
    if (original.has_time() && decoded.has_time()) {
      update_max(e.time_s, std::fabs(double(decoded.time_s[i]) - double(original.time_s[i])));
    }
  }
  return e;
}

inline MatchResult match_points(const ThermalCloud& original, const ThermalCloud& decoded,
                                const MatchTolerance& tolerance) {
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  MatchResult result;
  result.original_of.assign(decoded.size(), kNone);
  if (original.empty()) {
    result.unmatched = decoded.size();
    return result;
  }
  // Grid of cells at least `tolerance` wide: a point within tolerance lies in one of the 27 cells around.
  std::array<double, 3> lo{}, hi{};
  for (int c = 0; c < 3; ++c) lo[c] = hi[c] = original.position_m[0][c];
  for (const auto& p : original.position_m) {
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], double(p[c]));
      hi[c] = std::max(hi[c], double(p[c]));
    }
  }
  double cell = std::max(tolerance.position_m, 1e-9);
  for (int c = 0; c < 3; ++c) cell = std::max(cell, (hi[c] - lo[c] + 2 * tolerance.position_m) / 1.0e6);
  auto cell_index = [&](double v, int c) {
    return static_cast<std::int64_t>(std::floor((v - lo[c]) / cell)) + 1;
  };
  auto key_of = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return (static_cast<std::uint64_t>(x) << 42) | (static_cast<std::uint64_t>(y) << 21) |
           static_cast<std::uint64_t>(z);
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> grid(original.size());
  for (std::size_t i = 0; i < original.size(); ++i) {
    const auto& p = original.position_m[i];
    grid[i] = {key_of(cell_index(p[0], 0), cell_index(p[1], 1), cell_index(p[2], 2)), i};
  }
  std::sort(grid.begin(), grid.end());

  std::vector<bool> used(original.size(), false);
  auto scaled = [](double diff, double tol) {
    return tol > 0 ? std::fabs(diff) / tol : (diff == 0 ? 0.0 : 2.0);
  };
  for (std::size_t d = 0; d < decoded.size(); ++d) {
    const auto& q = decoded.position_m[d];
    const std::int64_t cx = cell_index(q[0], 0), cy = cell_index(q[1], 1), cz = cell_index(q[2], 2);
    std::size_t best = kNone;
    double best_distance = std::numeric_limits<double>::infinity();
    std::size_t candidates = 0;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          if (cx + dx < 0 || cy + dy < 0 || cz + dz < 0) continue;
          const std::uint64_t key = key_of(cx + dx, cy + dy, cz + dz);
          auto it = std::lower_bound(grid.begin(), grid.end(), std::make_pair(key, std::size_t{0}));
          for (; it != grid.end() && it->first == key; ++it) {
            const std::size_t o = it->second;
            const auto& p = original.position_m[o];
            double distance = 0.0;
            for (int c = 0; c < 3; ++c)
              distance = std::max(distance, scaled(double(q[c]) - p[c], tolerance.position_m));
            if (original.has_temperature() && decoded.has_temperature()) {
              distance =
                  std::max(distance, scaled(double(decoded.temperature_c[d]) - original.temperature_c[o],
                                            tolerance.temperature_c));
            }
            if (original.has_intensity() && decoded.has_intensity()) {
              distance = std::max(distance, scaled(double(decoded.intensity[d]) - original.intensity[o],
                                                   tolerance.intensity));
            }
            if (original.has_time() && decoded.has_time()) {
              distance = std::max(distance,
                                  scaled(double(decoded.time_s[d]) - original.time_s[o], tolerance.time_s));
            }
            if (distance > 1.0) continue;
            ++candidates;
            if (!used[o] && distance < best_distance) {
              best_distance = distance;
              best = o;
            }
          }
        }
      }
    }
    if (candidates > 1) ++result.ambiguous;
    if (best == kNone) {
      ++result.unmatched;
      continue;
    }
    used[best] = true;
    result.original_of[d] = best;
    const std::size_t o = best;
    for (int c = 0; c < 3; ++c) {
      update_max(result.max_error.position_m, std::fabs(double(q[c]) - double(original.position_m[o][c])));
    }
    if (original.has_temperature() && decoded.has_temperature()) {
      update_max(result.max_error.temperature_c,
                 std::fabs(double(decoded.temperature_c[d]) - double(original.temperature_c[o])));
    }
    if (original.has_intensity() && decoded.has_intensity()) {
      update_max(result.max_error.intensity,
                 std::fabs(double(decoded.intensity[d]) - double(original.intensity[o])));
    }
    if (original.has_time() && decoded.has_time()) {
      update_max(result.max_error.time_s, std::fabs(double(decoded.time_s[d]) - double(original.time_s[o])));
    }
  }
  return result;
}

}  // namespace thermolio::codec::testing
