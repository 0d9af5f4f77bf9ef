// extract_lidar_edges against a scene whose edges are known in closed form: boxes (a wall, a box on the
// ground turned 30 deg, a box hanging in the air in front of the wall) ray cast by the simulator from a
// sensor at a known pose, with range noise. Every kept edge must lie on a box edge; the box's near
// vertical corner and the wall's foot must be found; the hanging box's silhouettes against the wall and
// the ground (depth discontinuities) must not.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "common/calib/lidar_edges/BeamCells.hpp"
#include "common/calib/lidar_edges/LidarEdgeExtractor.hpp"
#include "common/calib/lidar_edges/PlaneFit.hpp"
#include "sim/scene/RayCaster.hpp"
#include "sim/scene/Scene.hpp"

namespace thermolio::calib {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Box {
  Eigen::Vector3d position_m, size_m;
  double yaw_deg;
};

// Scene file and the same boxes for the closed-form edges (the ground is the z = 0 plane).
const Box kWall{{8.2, 0, 1.5}, {0.4, 10, 3}, 0};
const Box kCrate{{5.0, 1.5, 0.5}, {1.0, 1.2, 1.0}, -30};
const Box kHanging{{4.0, -1.6, 2.0}, {0.6, 0.8, 0.5}, 0};  // 1.75 .. 2.25 m above the ground, 3.5 m before the wall
const Eigen::Vector3d kSensor(0, 0, 1.2);                   // LiDAR frame = world axes, origin here

std::string box_yaml(const char* name, const Box& b) {
  std::ostringstream s;
  s << "  - {name: " << name << ", material: concrete, shape: box, size_m: [" << b.size_m.x() << ", " << b.size_m.y()
    << ", " << b.size_m.z() << "], position_m: [" << b.position_m.x() << ", " << b.position_m.y() << ", "
    << b.position_m.z() << "], rotation_deg: [0, 0, " << b.yaw_deg << "]}\n";
  return s.str();
}

std::string write_scene(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto path = dir / "edges.yaml";
  std::ofstream f(path);
  f << "name: edges\nmaterials:\n  concrete: {emissivity: 0.94, reflectivity: 0.35, temperature_c: 28}\n"
    << "surfaces:\n  - {name: ground, material: concrete, shape: plane, size_m: [30, 30], position_m: [5, 0, 0]}\n"
    << box_yaml("wall", kWall) << box_yaml("crate", kCrate) << box_yaml("hanging", kHanging);
  return path.string();
}

struct Segment {
  Eigen::Vector3d a, b;  // LiDAR frame
};

std::vector<Segment> box_edges(const Box& box) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(box.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto corner = [&](int i) {
    const Eigen::Vector3d s((i & 1 ? 0.5 : -0.5) * box.size_m.x(), (i & 2 ? 0.5 : -0.5) * box.size_m.y(),
                            (i & 4 ? 0.5 : -0.5) * box.size_m.z());
    return Eigen::Vector3d(box.position_m + R * s - kSensor);
  };
  std::vector<Segment> edges;
  for (int i = 0; i < 8; ++i) {
    for (const int bit : {1, 2, 4}) {
      if (!(i & bit)) edges.push_back({corner(i), corner(i | bit)});
    }
  }
  return edges;
}

double distance_to_segment(const Eigen::Vector3d& p, const Segment& s) {
  const Eigen::Vector3d d = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (s.a + t * d)).norm();
}

// A Livox-like static scan: like the non-repetitive pattern accumulated over seconds, 1.5 M rays in
// random directions over +-35 deg azimuth and -35..+30 deg elevation (no scan rows, which would leave
// grazing surfaces sampled in lines), 1 cm Gaussian range noise.
std::vector<Eigen::Vector3f> scan(const std::string& scene_path) {
  const sim::Scene scene = sim::Scene::load(scene_path);
  const sim::RayCaster caster(scene);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> azimuth(-35 * kDeg, 35 * kDeg), elevation(-35 * kDeg, 30 * kDeg);
  std::vector<Eigen::Vector3f> dirs(1'500'000);
  for (Eigen::Vector3f& d : dirs) {
    const double az = azimuth(rng), el = elevation(rng);
    d = Eigen::Vector3f(float(std::cos(el) * std::cos(az)), float(std::cos(el) * std::sin(az)), float(std::sin(el)));
  }
  std::vector<sim::RayHit> hits(dirs.size());
  caster.intersect(kSensor.cast<float>(), dirs, hits, 60.0f);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (hits[i].hit()) points.push_back(dirs[i] * (hits[i].distance_m + noise(rng)));
  }
  return points;
}

class LidarEdgeExtractorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto dir = std::filesystem::temp_directory_path() / ("calib_lidar_edges_" + std::to_string(::getpid()));
    points_ = new std::vector<Eigen::Vector3f>(scan(write_scene(dir)));
    std::filesystem::remove_all(dir);
    truth_ = new std::vector<Segment>();
    for (const Box& b : {kWall, kCrate, kHanging}) {
      for (const Segment& s : box_edges(b)) truth_->push_back(s);
    }
  }
  static void TearDownTestSuite() {
    delete points_;
    delete truth_;
  }
  static double distance_to_truth(const Eigen::Vector3d& p) {
    double best = 1e9;
    for (const Segment& s : *truth_) best = std::min(best, distance_to_segment(p, s));
    return best;
  }
  // Distance across the nearest true edge: the smallest distance to a segment's line over the segments
  // whose extent (plus `overshoot_m` at both ends) the point projects into.
  static double lateral_distance_to_truth(const Eigen::Vector3d& p, double overshoot_m = 0.06) {
    double best = 1e9;
    for (const Segment& s : *truth_) {
      const Eigen::Vector3d d = s.b - s.a;
      const double length = d.norm();
      const Eigen::Vector3d u = d / length;
      const double t = (p - s.a).dot(u);
      if (t < -overshoot_m || t > length + overshoot_m) continue;
      best = std::min(best, (p - s.a - t * u).norm());
    }
    return best;
  }
  // Length of the extracted edge points within tolerance of segment s.
  static double found_length(const LidarEdges& edges, const Segment& s, double tolerance_m, double spacing_m) {
    std::size_t n = 0;
    for (const LidarEdgePoint& p : edges.points) n += distance_to_segment(p.point_m, s) < tolerance_m;
    return double(n) * spacing_m;
  }
  static std::vector<Eigen::Vector3f>* points_;
  static std::vector<Segment>* truth_;
};
std::vector<Eigen::Vector3f>* LidarEdgeExtractorTest::points_ = nullptr;
std::vector<Segment>* LidarEdgeExtractorTest::truth_ = nullptr;

TEST_F(LidarEdgeExtractorTest, EveryEdgeLiesOnABoxEdge) {
  const LidarEdges edges = extract_lidar_edges(*points_);
  EXPECT_EQ(edges.input_points, points_->size());
  EXPECT_GE(edges.plane_count, 6u);  // ground, wall, 2 crate faces + top, hanging box faces
  ASSERT_GE(edges.lines.size(), 5u);
  EXPECT_EQ(lidar_edges_verdict(edges), "");
  double worst = 0, worst_lateral = 0;
  for (const LidarEdgePoint& p : edges.points) {
    worst = std::max(worst, distance_to_truth(p.point_m));
    worst_lateral = std::max(worst_lateral, lateral_distance_to_truth(p.point_m));
  }
  // Planes fitted to thousands of denoised points: the lines sit within millimetres of the true edges
  // across them; along them a stretch may run a support bin (4 cm) past a corner.
  EXPECT_LT(worst_lateral, 0.015) << "an edge point off every true edge line: a false edge";
  EXPECT_LT(worst, 0.06) << "an edge point beyond the end of every true edge";
  for (const LidarEdgeLine& l : edges.lines) {
    EXPECT_GT(l.angle_between_planes_deg, 30.0);
    EXPECT_LT(l.angle_between_planes_deg, 150.0);
    EXPECT_NEAR(l.normal_a.norm(), 1.0, 1e-9);
  }
  for (const LidarEdgePoint& p : edges.points) {
    const LidarEdgeLine& l = edges.lines.at(p.line);
    EXPECT_NEAR(std::abs(p.direction.dot((l.end_m - l.start_m).normalized())), 1.0, 1e-9);
  }
}

TEST_F(LidarEdgeExtractorTest, FindsTheCrateCornerAndTheWallFoot) {
  const LidarEdgeConfig config;
  const LidarEdges edges = extract_lidar_edges(*points_, config);
  // The crate's vertical edge nearest the sensor (both its faces are seen): 1 m long.
  Segment corner{};
  double nearest = 1e9;
  for (const Segment& s : box_edges(kCrate)) {
    if (std::abs((s.b - s.a).normalized().z()) > 0.99 && s.a.head<2>().norm() < nearest) {
      nearest = s.a.head<2>().norm();
      corner = s;
    }
  }
  EXPECT_GT(found_length(edges, corner, 0.02, config.sample_spacing_m), 0.6);
  // The wall's foot (concave, wall face x = 8 meets the ground): y in [-5, 5] minus what the crate hides.
  const Segment foot{Eigen::Vector3d(8.0, -5, 0) - kSensor, Eigen::Vector3d(8.0, 5, 0) - kSensor};
  EXPECT_GT(found_length(edges, foot, 0.02, config.sample_spacing_m), 5.0);
}

TEST_F(LidarEdgeExtractorTest, NoEdgeWhereTheHangingBoxStandsInFrontOfTheWall) {
  const LidarEdges edges = extract_lidar_edges(*points_);
  // Any point on the wall's face plane (x = 8) above its foot would be the hanging box's faces meeting the
  // wall's plane, which they never touch.
  for (const LidarEdgePoint& p : edges.points) {
    const Eigen::Vector3d w = p.point_m + kSensor;
    EXPECT_FALSE(std::abs(w.x() - 8.0) < 0.05 && w.z() > 0.1) << "edge point at " << w.transpose();
  }
  // The same scan without the depth-continuity test (support looked for up to 10 m from the line): the
  // silhouettes come back, so the check above can fail.
  LidarEdgeConfig no_continuity;
  no_continuity.support_band_m = 10.0;
  no_continuity.pair_search_distance_m = 10.0;
  const LidarEdges loose = extract_lidar_edges(*points_, no_continuity);
  double worst = 0;
  for (const LidarEdgePoint& p : loose.points) worst = std::max(worst, distance_to_truth(p.point_m));
  EXPECT_GT(worst, 0.2);
}

TEST(LidarEdgeExtractor, CurvedOrScatteredScansHaveNoPlanes) {
  std::mt19937_64 rng(5);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_real_distribution<float> uniform(-3.0f, 3.0f);
  std::vector<Eigen::Vector3f> sphere, scattered;
  for (int i = 0; i < 200'000; ++i) {
    // A sphere of radius 3 m around a point 5 m ahead: smooth, but nowhere flat within 1.2 cm.
    const Eigen::Vector3f d = Eigen::Vector3f(normal(rng), normal(rng), normal(rng)).normalized();
    sphere.push_back(Eigen::Vector3f(5, 0, 0) + 3.0f * d);
    scattered.emplace_back(uniform(rng) + 5, uniform(rng), uniform(rng));
  }
  for (const auto* cloud : {&sphere, &scattered}) {
    const LidarEdges edges = extract_lidar_edges(*cloud);
    EXPECT_LT(edges.plane_count, 2u);
    EXPECT_TRUE(edges.lines.empty());
    EXPECT_NE(lidar_edges_verdict(edges).find("no planes"), std::string::npos) << lidar_edges_verdict(edges);
  }
  EXPECT_EQ(lidar_edges_verdict(extract_lidar_edges({})), "no LiDAR points");
}

TEST(LidarEdgeExtractor, BeamCellsAverageAlongTheBeamAndKeepSurfacesApart) {
  // 200 returns along one beam direction from a wall at 5 m with 2 cm range noise, and 50 from a pole at
  // 2 m crossing the same cell: two means, each on its surface, the wall's within 3 sigma / sqrt(200).
  std::mt19937_64 rng(9);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  const Eigen::Vector3f beam = Eigen::Vector3f(1.0f, 0.001f, 0.001f).normalized();
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 200; ++i) points.push_back(beam * (5.0f + noise(rng)));
  for (int i = 0; i < 50; ++i) points.push_back(beam * (2.0f + noise(rng)));
  std::vector<Eigen::Vector3d> means = beam_cell_means(points, {});
  ASSERT_EQ(means.size(), 2u);
  std::sort(means.begin(), means.end(), [](const auto& a, const auto& b) { return a.norm() < b.norm(); });
  EXPECT_NEAR(means[0].norm(), 2.0, 3 * 0.02 / std::sqrt(50.0));
  EXPECT_NEAR(means[1].norm(), 5.0, 3 * 0.02 / std::sqrt(200.0));
  BeamCellConfig bad;
  bad.cell_size_deg = 0;
  EXPECT_THROW(beam_cell_means(points, bad), std::invalid_argument);
}

TEST(LidarEdgeExtractor, VoxelCentroidsAverageEachVoxel) {
  // Two clusters in two voxels: one centroid each, at the cluster means.
  const std::vector<Eigen::Vector3f> points{{0.01f, 0.01f, 0.01f}, {0.02f, 0.02f, 0.02f}, {1.01f, 1.01f, 1.01f}};
  std::vector<Eigen::Vector3d> c = voxel_centroids(points, 0.1);
  ASSERT_EQ(c.size(), 2u);
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  EXPECT_NEAR(c[0].x(), 0.015, 1e-6);
  EXPECT_NEAR(c[1].x(), 1.01, 1e-6);
}

TEST(LidarEdgeExtractor, ConfigErrorsNameTheField) {
  LidarEdgeConfig c;
  c.voxel_size_m = -1;
  try {
    extract_lidar_edges({}, c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("voxel_size_m"), std::string::npos) << e.what();
  }
  c = {};
  c.min_plane_angle_deg = 95;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
