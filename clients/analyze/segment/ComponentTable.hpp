#pragma once
// What the tables of a segmentation (`segment`'s and `report`'s) show of it: the totals per class, and which
// components they leave out as clutter (an `other` component under 0.5 m^2; the JSON and the labels keep all).
#include <array>
#include <cstddef>

#include "clients/analyze/segment/Segmentation.hpp"

namespace thermolio::analyze::segment {

struct ClassTotal {
  std::size_t components = 0, voxels = 0;
  double area_m2 = 0;
};

inline std::array<ClassTotal, kSurfaceClassCount> class_totals(const Segmentation& s) {
  std::array<ClassTotal, kSurfaceClassCount> totals{};
  for (const SegmentedComponent& c : s.components) {
    ClassTotal& t = totals[static_cast<std::size_t>(c.surface_class)];
    ++t.components;
    t.voxels += c.voxels;
    t.area_m2 += c.area_m2;
  }
  return totals;
}

inline constexpr double kClutterMaxAreaM2 = 0.5;

inline bool is_clutter(const SegmentedComponent& c) {
  return c.surface_class == SurfaceClass::kOther && c.area_m2 < kClutterMaxAreaM2;
}

}  // namespace thermolio::analyze::segment
