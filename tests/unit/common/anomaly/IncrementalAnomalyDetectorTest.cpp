// The incremental detector against a full examination of the same voxels, after every step of a map that
// grows the way a walk builds it: a wall (x = 0) standing on a floor is revealed strip by strip, and every
// step also observes again a share of what is already there (the voxel's mean position, temperature, scatter
// and count move). On the way a cold patch appears and then grows, a window (a sharp-edged cold rectangle,
// set aside as a reflection, which takes the second pass) comes into view, part of the wall warms as the sun
// reaches it, and some voxels go. The patch grows into a cold strip the camera does not see again then. The
// full examination is a fresh detector fed the same voxels in another order; the two must report the same
// anomalies, set-asides and dT map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "common/anomaly/AnomalyDetector.hpp"

namespace thermolio::anomaly {
namespace {

constexpr double kVoxel = 0.02;

double smoothstep_weight(double distance, double half_width, double edge) {
  const double t = std::clamp((half_width + edge / 2 - distance) / edge, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// The true temperature of a wall point (y, z) at step `step`.
double wall_temperature(double y, double z, int step) {
  double t = 20.0;
  if (step >= 3) {  // a cold patch appears, then grows
    const double radius = step >= 5 ? 0.4 : 0.25;
    t += -1.2 * smoothstep_weight(std::hypot(y - 1.0, z - 1.2), radius, 0.15);
  }
  // A cold strip just above the patch, apart from it until the patch has grown into it: their regions join.
  if (y >= 0.85 && y <= 1.15 && z >= 1.64 && z <= 1.9) t -= 1.0;
  if (y >= 2.6 && y <= 3.5 && z >= 0.6 && z <= 1.4) t = 17.0;  // the window mirrors the sky
  const double crack = std::abs((y - 3.8) - 0.1 * (z - 1.0));
  if (z > 0.5 && z < 1.7 && crack < 0.02) t -= 0.8;
  if (step >= 6) t += 0.3 * std::clamp((1.8 - y) / 0.5, 0.0, 1.0);  // the sun reaches this end of the wall
  return t;
}

struct GrowingMap {
  std::vector<SurfaceVoxel> voxels;
  std::vector<Eigen::Vector2d> wall_yz;        // NaN x for floor voxels
  std::vector<std::uint8_t> on_wall, present;  // present: 0 not yet seen, 1 in the map, 2 gone
  std::mt19937 rng{11};
  std::normal_distribution<float> noise{0.0f, 0.04f};
  std::normal_distribution<float> depth{0.0f, 0.004f};
};

// Reveals the wall up to y < revealed_y (and the floor in front of it), and observes again the voxels already
// there that `seen` selects (by their (y, z) on the wall, or (y, 0) on the floor); returns the indices set.
template <typename Seen>
std::vector<std::uint32_t> grow(GrowingMap& m, double revealed_y, int step, Seen&& seen) {
  std::vector<std::uint32_t> changed;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const auto temperature_of = [&](std::size_t i) {
    if (!m.on_wall[i]) return 15.0f + m.noise(m.rng);
    return float(wall_temperature(m.wall_yz[i].x(), m.wall_yz[i].y(), step)) + m.noise(m.rng);
  };
  for (std::size_t i = 0; i < m.voxels.size(); ++i) {
    if (m.present[i] != 1 || !seen(m.wall_yz[i])) continue;
    SurfaceVoxel& v = m.voxels[i];
    // One more observation: the mean position moves a little, the temperature (as if the mean had settled)
    // is the surface's now.
    v.temperature_c = temperature_of(i);
    v.position_m.x() += 0.25f * m.depth(m.rng);
    v.temperature_std_c = 0.03f + 0.01f * float(uniform(m.rng));
    ++v.observations;
    changed.push_back(static_cast<std::uint32_t>(i));
  }
  std::size_t index = 0;
  for (double y = 0.01; y < 4.0; y += kVoxel) {
    for (double z = 0.01; z < 2.4; z += kVoxel, ++index) {
      if (index >= m.voxels.size()) {
        m.voxels.emplace_back();
        m.wall_yz.emplace_back(y, z);
        m.on_wall.push_back(1);
        m.present.push_back(0);
      }
      if (m.present[index] || y >= revealed_y) continue;
      m.present[index] = 1;
      m.voxels[index] = {Eigen::Vector3f(m.depth(m.rng), float(y), float(z)), 0.0f, 0.03f, 2};
      m.voxels[index].temperature_c = temperature_of(index);
      changed.push_back(static_cast<std::uint32_t>(index));
    }
    for (double x = -1.49; x < -0.01; x += kVoxel, ++index) {
      if (index >= m.voxels.size()) {
        m.voxels.emplace_back();
        m.wall_yz.emplace_back(y, 0.0);
        m.on_wall.push_back(0);
        m.present.push_back(0);
      }
      if (m.present[index] || y >= revealed_y) continue;
      m.present[index] = 1;
      m.voxels[index] = {Eigen::Vector3f(float(x), float(y), m.depth(m.rng)), 0.0f, 0.03f, 2};
      m.voxels[index].temperature_c = temperature_of(index);
      changed.push_back(static_cast<std::uint32_t>(index));
    }
  }
  return changed;
}

DetectionResult full_examination(const GrowingMap& m, std::uint32_t shuffle_seed) {
  std::vector<std::uint32_t> order;
  for (std::uint32_t i = 0; i < m.voxels.size(); ++i)
    if (m.present[i] == 1) order.push_back(i);
  std::shuffle(order.begin(), order.end(), std::mt19937(shuffle_seed));
  IncrementalAnomalyDetector full(AnomalyConfig{}, kVoxel);
  for (std::uint32_t i : order) full.set(i, m.voxels[i]);
  full.update();
  return full.result();
}

void expect_same(const DetectionResult& incremental, const DetectionResult& full, int step) {
  SCOPED_TRACE("step " + std::to_string(step));
  EXPECT_EQ(incremental.voxels, full.voxels);
  EXPECT_EQ(incremental.patches, full.patches);
  EXPECT_EQ(incremental.edge_voxels, full.edge_voxels);
  EXPECT_EQ(incremental.clutter_voxels, full.clutter_voxels);
  EXPECT_EQ(incremental.examined_voxels, full.examined_voxels);
  EXPECT_NEAR(incremental.examined_area_m2, full.examined_area_m2, 1e-6);
  ASSERT_EQ(incremental.anomalies.size(), full.anomalies.size());
  for (std::size_t k = 0; k < full.anomalies.size(); ++k) {
    const Anomaly &a = incremental.anomalies[k], &b = full.anomalies[k];
    EXPECT_EQ(a.kind, b.kind) << k;
    EXPECT_LT((a.centroid_m - b.centroid_m).norm(), 1e-6) << k;
    EXPECT_NEAR(a.area_m2, b.area_m2, 1e-6) << k;
    EXPECT_NEAR(a.delta_temperature_c, b.delta_temperature_c, 1e-5) << k;
    EXPECT_NEAR(a.peak_delta_temperature_c, b.peak_delta_temperature_c, 1e-5) << k;
    EXPECT_NEAR(a.edge_width_m, b.edge_width_m, 1e-6) << k;
    std::vector<std::uint32_t> va = a.voxel_indices, vb = b.voxel_indices;
    std::sort(va.begin(), va.end()), std::sort(vb.begin(), vb.end());
    EXPECT_EQ(va, vb) << k;
  }
  const auto sorted = [](std::vector<SetAside> s) {
    std::sort(s.begin(), s.end(), [](const SetAside& x, const SetAside& y) {
      return std::lexicographical_compare(x.centroid_m.data(), x.centroid_m.data() + 3, y.centroid_m.data(),
                                          y.centroid_m.data() + 3);
    });
    return s;
  };
  const std::vector<SetAside> sa = sorted(incremental.set_aside), sb = sorted(full.set_aside);
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) {
    EXPECT_LT((sa[k].centroid_m - sb[k].centroid_m).norm(), 1e-6) << k;
    EXPECT_STREQ(sa[k].reason, sb[k].reason) << k;
  }
  // The incremental one also spans indices erased at the end.
  const std::size_t n = std::max(incremental.delta_temperature_c.size(), full.delta_temperature_c.size());
  const auto delta = [](const DetectionResult& r, std::size_t i) {
    return i < r.delta_temperature_c.size() ? r.delta_temperature_c[i] : std::nanf("");
  };
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = delta(incremental, i), y = delta(full, i);
    if (std::isnan(x) != std::isnan(y) || (!std::isnan(x) && std::abs(x - y) > 1e-6f)) ++differing;
  }
  EXPECT_EQ(differing, 0u) << "voxels whose dT differs";
}

TEST(IncrementalAnomalyDetector, EqualsAFullExaminationAfterEveryStepOfAGrowingMap) {
  GrowingMap m;
  IncrementalAnomalyDetector incremental(AnomalyConfig{}, kVoxel);
  std::vector<std::size_t> anomalies_per_step, set_aside_per_step;
  std::vector<double> patch_area_per_step;
  for (int step = 0; step < 9; ++step) {
    const double revealed_y = std::min(4.0, 0.6 * (step + 1));
    // The camera sees the last metre walked, and at steps 3 and 5 also where the patch appears and grows; at
    // step 6 the warmed end of the wall.
    const auto seen = [&](const Eigen::Vector2d& yz) {
      if (yz.x() >= revealed_y - 1.0) return true;
      // (not the strip above it: the grown patch reaches an untouched region)
      if ((step == 3 || step == 5) && (yz - Eigen::Vector2d(1.0, 1.2)).norm() < 0.7 && yz.y() < 1.64)
        return true;
      return step == 6 && yz.x() < 1.8;
    };
    for (std::uint32_t i : grow(m, revealed_y, step, seen)) incremental.set(i, m.voxels[i]);
    if (step == 7) {  // some voxels go (a passer-by's returns cleared from the floor), for good
      for (std::uint32_t i = 0; i < m.voxels.size(); ++i)
        if (m.present[i] == 1 && !m.on_wall[i] && std::abs(m.wall_yz[i].x() - 3.0) < 0.3 && i % 3 == 0)
          m.present[i] = 2, incremental.erase(i);
    }
    const ExaminationWork work = incremental.update();
    const DetectionResult r = incremental.result();
    expect_same(r, full_examination(m, 100 + step), step);
    anomalies_per_step.push_back(r.anomalies.size());
    set_aside_per_step.push_back(r.set_aside.size());
    if (step == 8) {
      // The camera saw the last metre of four: only its cells are fitted again. (On a wall this small every
      // background lies within reach of the change; the benchmark shows the saving on a large map.)
      EXPECT_LT(work.refitted_cells * 2, r.patches);
      EXPECT_LT(work.reexamined_voxels, 2 * r.voxels) << "of two passes over " << r.voxels;
    }
    const Anomaly* patch = nullptr;
    for (const Anomaly& a : r.anomalies)
      if ((a.centroid_m - Eigen::Vector3d(0, 1.0, 1.2)).norm() < 0.3) patch = &a;
    patch_area_per_step.push_back(patch ? patch->area_m2 : 0.0);
  }
  // The comparisons above were of something: the patch shows up and grows, the window is set aside, the
  // crack found.
  EXPECT_EQ(anomalies_per_step[2], 0u) << "before the patch appears";
  EXPECT_GT(patch_area_per_step[3], 0.1) << "the cold patch";
  EXPECT_GT(patch_area_per_step[5], 2 * patch_area_per_step[3]) << "the patch grown";
  EXPECT_GT(patch_area_per_step[8], 0.3) << "the patch on the warmed wall";
  EXPECT_EQ(anomalies_per_step.back(), 2u) << "the patch and the crack";
  EXPECT_GE(set_aside_per_step.back(), 1u) << "the window";
}

TEST(IncrementalAnomalyDetector, AnUnchangedMapIsNotExaminedAgain) {
  GrowingMap m;
  IncrementalAnomalyDetector detector(AnomalyConfig{}, kVoxel);
  for (std::uint32_t i : grow(m, 2.0, 4, [](const Eigen::Vector2d&) { return false; }))
    detector.set(i, m.voxels[i]);
  detector.update();
  const std::vector<Anomaly> before = detector.anomalies();
  ASSERT_FALSE(before.empty());
  // The same values again are no change.
  for (std::uint32_t i = 0; i < m.voxels.size(); ++i)
    if (m.present[i] == 1) detector.set(i, m.voxels[i]);
  const ExaminationWork work = detector.update();
  EXPECT_EQ(work.changed_voxels, 0u);
  EXPECT_EQ(work.reexamined_voxels, 0u);
  EXPECT_TRUE(detector.changed_region().empty());
  EXPECT_EQ(detector.anomalies().size(), before.size());
}

TEST(IncrementalAnomalyDetector, ReportsTheRegionWhereAnomaliesChanged) {
  GrowingMap m;
  IncrementalAnomalyDetector detector(AnomalyConfig{}, kVoxel);
  for (std::uint32_t i : grow(m, 4.0, 2, [](const Eigen::Vector2d&) { return false; }))
    detector.set(i, m.voxels[i]);
  detector.update();
  // The cold patch appears (step 3's temperatures) around (y, z) = (1.0, 1.2).
  for (std::uint32_t i = 0; i < m.voxels.size(); ++i) {
    if (m.present[i] != 1 || !m.on_wall[i] || (m.wall_yz[i] - Eigen::Vector2d(1.0, 1.2)).norm() > 0.5)
      continue;
    m.voxels[i].temperature_c =
        float(wall_temperature(m.wall_yz[i].x(), m.wall_yz[i].y(), 3)) + m.noise(m.rng);
    detector.set(i, m.voxels[i]);
  }
  detector.update();
  ASSERT_FALSE(detector.changed_region().empty());
  bool patch_inside = false;
  for (const Eigen::AlignedBox3d& box : detector.changed_region()) {
    EXPECT_LT(box.center().y(), 3.0) << "only the patch changed, not the crack";
    patch_inside = patch_inside || box.contains(Eigen::Vector3d(box.center().x(), 1.0, 1.2));
  }
  EXPECT_TRUE(patch_inside);
}

// Two cold rectangles a voxel apart, the gap on a cell boundary: when the gap's voxels turn cold the cell
// holding them is examined again, the rectangle beyond the boundary is not (its background does not move),
// and its region must still join the new one.
TEST(IncrementalAnomalyDetector, ARegionNotTouchedJoinsTheOneThatChanged) {
  std::vector<SurfaceVoxel> voxels;
  std::mt19937 rng(4);
  std::normal_distribution<float> noise(0.0f, 0.03f);
  std::vector<std::uint32_t> gap;
  for (double y = 0.01; y < 3.0; y += kVoxel)
    for (double z = 0.01; z < 2.0; z += kVoxel) {
      float t = 20.0f + noise(rng);
      const bool in_z = z > 1.0 && z < 1.3;
      if (in_z && ((y > 0.1 && y < 0.48) || (y > 0.5 && y < 0.9))) t -= 1.0f;
      if (in_z && std::abs(y - 0.49) < 0.005) gap.push_back(static_cast<std::uint32_t>(voxels.size()));
      voxels.push_back({Eigen::Vector3f(0.0f, float(y), float(z)), t, 0.03f, 3});
    }
  ASSERT_FALSE(gap.empty());
  IncrementalAnomalyDetector incremental(AnomalyConfig{}, kVoxel);
  for (std::uint32_t i = 0; i < voxels.size(); ++i) incremental.set(i, voxels[i]);
  incremental.update();
  const std::size_t apart = incremental.result().set_aside.size() + incremental.result().anomalies.size();
  for (std::uint32_t i : gap) {
    voxels[i].temperature_c -= 1.0f;
    incremental.set(i, voxels[i]);
  }
  const ExaminationWork work = incremental.update();
  EXPECT_LT(work.reexamined_voxels, voxels.size()) << "the far rectangle was not examined again";
  const DetectionResult r = incremental.result();
  const DetectionResult full = AnomalyDetector(AnomalyConfig{}, kVoxel).detect(voxels);
  expect_same(r, full, 1);
  EXPECT_LT(r.set_aside.size() + r.anomalies.size(), apart) << "the two rectangles are one region now";
}

TEST(IncrementalAnomalyDetector, RefusesAPositionWithoutAKey) {
  IncrementalAnomalyDetector detector(AnomalyConfig{}, kVoxel);
  EXPECT_THROW(detector.set(0, {Eigen::Vector3f(0, std::nanf(""), 0), 20.0f, 0.0f, 1}),
               std::invalid_argument);
  EXPECT_THROW(IncrementalAnomalyDetector(AnomalyConfig{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::anomaly
