// The LIO benchmark trajectories (sim/trajectories/overpass-loop, hall-loop, fast-turns) keep structure in
// the LiDAR's view all the way: every 0.1 s scan (one each second, every 8th shot of the real scan pattern,
// ray cast in the real scene from the pose at each shot's instant) has enough returns, and the surfaces hit
// constrain translation in every direction — the smallest eigenvalue of the mean of n n^T over the hits'
// normals (point-to-plane ICP's translational information per point; 0 for a single plane or two planes)
// stays above a floor in 95 % of the scans. Pointing at the sky or at one wall would fail here before any LIO run.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "sim/app/LivoxSetup.hpp"
#include "sim/app/SimOptions.hpp"
#include "sim/app/SimulatedWorld.hpp"

namespace thermolio::sim {
namespace {

struct ViewFigures {
  double min_returns_fraction = 1, median_returns_fraction = 0;
  double min_eigen = 1, p5_eigen = 0;
};

ViewFigures views(const std::string& scene, const std::string& trajectory, const std::string& lidar) {
  SimOptions o;
  o.world.scene = scene;
  o.world.trajectory = trajectory;
  o.lidar_model = lidar;
  const SimulatedWorld world(o.world, simulated_rig(o));
  const LivoxSetup setup = livox_setup(o);
  const LivoxScanPattern pattern(setup.pattern);
  const double rate = setup.pattern.point_rate_hz;
  std::vector<double> fractions, eigens;
  std::vector<std::pair<double, double>> worst;  // (eigenvalue, t)
  const double end = std::min(world.trajectory().duration_s(), 120.0);
  for (double t0 = 0.0; t0 + 0.1 <= end; t0 += 1.0) {
    const auto first = static_cast<std::uint64_t>(t0 * rate), count = static_cast<std::uint64_t>(0.1 * rate);
    std::vector<Ray> rays;
    for (std::uint64_t k = first; k < first + count; k += 8) {
      const Eigen::Isometry3d T = world.T_world_lidar(pattern.time_of_point_s(k));
      rays.push_back({T.translation().cast<float>(), (T.linear() * pattern.ray_direction(k)).cast<float>()});
    }
    std::vector<RayHit> hits(rays.size());
    world.caster().intersect(rays, hits, 100.0f);  // LIO maps use returns to ~100 m
    Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
    int n = 0;
    for (const RayHit& h : hits) {
      if (!h.hit() || h.distance_m < 1.0f) continue;
      info += (h.normal.cast<double>() * h.normal.cast<double>().transpose());
      ++n;
    }
    fractions.push_back(double(n) / double(rays.size()));
    eigens.push_back(n > 0 ? Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(info / n).eigenvalues()[0] : 0.0);
    worst.emplace_back(eigens.back(), t0);
  }
  std::sort(worst.begin(), worst.end());
  std::printf("  weakest scans at t =");
  for (std::size_t i = 0; i < std::min<std::size_t>(6, worst.size()); ++i)
    std::printf(" %.0f s (%.4f)", worst[i].second, worst[i].first);
  std::printf("\n");
  ViewFigures f;
  std::sort(fractions.begin(), fractions.end());
  std::sort(eigens.begin(), eigens.end());
  f.min_returns_fraction = fractions.front();
  f.median_returns_fraction = fractions[fractions.size() / 2];
  f.min_eigen = eigens.front();
  f.p5_eigen = eigens[eigens.size() / 20];
  std::printf("%s %s: returns per scan min %.2f median %.2f of the shots; weakest direction min %.3f p5 %.3f\n",
              trajectory.c_str(), lidar.c_str(), f.min_returns_fraction, f.median_returns_fraction, f.min_eigen,
              f.p5_eigen);
  return f;
}

void expect_structure(const std::string& scene, const std::string& trajectory) {
  for (const std::string lidar : {"avia", "mid70"}) {
    const ViewFigures f = views(scene, trajectory, lidar);
    // Every scan: at least a quarter of the shots return (no scan at the sky); at least 95 % of the scans
    // have >= 0.2 % of their returns' information along the weakest direction (~50 points of an Avia scan,
    // ~20 of a Mid-70's). A few scans are weaker (passing under the deck, the end pose facing the side face):
    // the printed times say where, and the LIO's IMU carries it through them.
    EXPECT_GT(f.min_returns_fraction, 0.25) << trajectory << " " << lidar;
    EXPECT_GT(f.p5_eigen, 0.002) << trajectory << " " << lidar;
  }
}

TEST(BenchmarkViews, OverpassLoop) { expect_structure("overpass", "overpass-loop"); }
TEST(BenchmarkViews, HallLoop) { expect_structure("hall", "hall-loop"); }
TEST(BenchmarkViews, FastTurns) { expect_structure("overpass", "fast-turns"); }

}  // namespace
}  // namespace thermolio::sim
