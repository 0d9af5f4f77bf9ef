// Embree ray casting against geometry whose answers are known in closed form: distances and normals on a
// rotated box and a plane, the same hits whatever the query mode, OBJ and PLY meshes hitting exactly where
// the equivalent primitive does, occlusion, and the closest-point query against a hand computation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "sim/scene/RayCaster.hpp"
#include "sim/scene/SceneLoader.hpp"
#include "tests/unit/sim/scene/SceneTestFiles.hpp"

namespace thermolio::sim {
namespace {

using test::basic_materials;
using test::write_file;

Scene scene_from(const std::string& file, const std::string& surfaces) {
  return Scene::load(write_file(file, "name: t\n" + basic_materials() + surfaces));
}

TEST(RayCaster, RotatedBoxHitAtTheAnalyticDistanceAndNormal) {
  const Scene scene = scene_from("box.yaml", R"(surfaces:
  - {name: b, material: stone, shape: box, size_m: [2, 4, 6], position_m: [1, 2, 3], rotation_deg: [0, 0, 30]}
)");
  const RayCaster caster(scene);
  const Eigen::Matrix3d r = rotation_from_rpy_deg(Eigen::Vector3d(0, 0, 30));
  const Eigen::Vector3d centre(1, 2, 3);
  // Towards the +x face (half size 1) from 10 m out along the box's own x axis, slightly off centre.
  const Eigen::Vector3d ax = r.col(0);
  const Eigen::Vector3d target = centre + 1.0 * ax + 0.3 * r.col(1) - 0.7 * r.col(2);
  const Eigen::Vector3d origin = target + 10.0 * ax;
  const RayHit h = caster.intersect(Ray{origin.cast<float>(), (-ax).cast<float>()});
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.surface_id, 0);
  EXPECT_NEAR(h.distance_m, 10.0f, 1e-4f);
  EXPECT_LT((h.normal.cast<double>() - ax).norm(), 1e-5);
  EXPECT_LT((h.point.cast<double>() - target).norm(), 1e-4);
  // Oblique ray onto the top face (z = 6 in world, the box is only yawed): t = height / cos.
  const Eigen::Vector3d dir = Eigen::Vector3d(0.2, -0.1, -1.0).normalized();
  const Eigen::Vector3d top_point = centre + Eigen::Vector3d(0.1, 0.2, 3.0);
  const Eigen::Vector3d o2 = top_point - 4.0 * dir;
  const RayHit h2 = caster.intersect(Ray{o2.cast<float>(), dir.cast<float>()});
  ASSERT_TRUE(h2.hit());
  EXPECT_NEAR(h2.distance_m, 4.0f, 1e-4f);
  EXPECT_LT((h2.normal - Eigen::Vector3f::UnitZ()).norm(), 1e-5f);
  // Misses: beside the box, and stopped by max distance.
  EXPECT_FALSE(caster.intersect(Ray{Eigen::Vector3f(50, 50, 50), Eigen::Vector3f::UnitZ()}).hit());
  EXPECT_FALSE(caster.intersect(Ray{o2.cast<float>(), dir.cast<float>()}, 3.9f).hit());
}

TEST(RayCaster, PlaneHitAndNormalFacingItsRotation) {
  // A wall facing -x at x = 12, as the hall's facade glass is built.
  const Scene scene = scene_from("plane.yaml", R"(surfaces:
  - {name: p, material: stone, shape: plane, size_m: [3, 2], position_m: [12, 0, 1.5], rotation_deg: [0, -90, 0]}
)");
  const RayCaster caster(scene);
  const Eigen::Vector3f dir = Eigen::Vector3f(1.0f, 0.05f, 0.1f).normalized();
  const RayHit h = caster.intersect(Ray{Eigen::Vector3f(2, 0, 1), dir});
  ASSERT_TRUE(h.hit());
  EXPECT_NEAR(h.distance_m, 10.0f / dir.x(), 1e-4f);
  EXPECT_LT((h.normal - Eigen::Vector3f(-1, 0, 0)).norm(), 1e-5f);
  // Size: local x is world z (3 m high, 0 .. 3), local y world y (2 m wide).
  EXPECT_TRUE(caster.intersect(Ray{Eigen::Vector3f(2, 0.9f, 2.9f), Eigen::Vector3f::UnitX()}).hit());
  EXPECT_FALSE(caster.intersect(Ray{Eigen::Vector3f(2, 1.1f, 1.0f), Eigen::Vector3f::UnitX()}).hit());
  EXPECT_FALSE(caster.intersect(Ray{Eigen::Vector3f(2, 0.0f, 3.1f), Eigen::Vector3f::UnitX()}).hit());
}

TEST(RayCaster, CylinderAndSphereWithinTessellationError) {
  const Scene scene = scene_from("round.yaml", R"(surfaces:
  - {name: c, material: stone, shape: cylinder, radius_m: 1, height_m: 2, segments: 256, position_m: [0, 0, 0]}
  - {name: s, material: stone, shape: sphere, radius_m: 2, segments: 256, position_m: [10, 0, 0]}
)");
  const RayCaster caster(scene);
  const RayHit c = caster.intersect(Ray{Eigen::Vector3f(-5, 0.3f, 0.5f), Eigen::Vector3f::UnitX()});
  ASSERT_EQ(c.surface_id, 0);
  EXPECT_NEAR(c.distance_m, 5.0f - std::sqrt(1.0f - 0.09f), 2e-4f);
  const RayHit top = caster.intersect(Ray{Eigen::Vector3f(0.2f, 0.1f, 5), -Eigen::Vector3f::UnitZ()});
  EXPECT_NEAR(top.distance_m, 4.0f, 1e-5f);  // cap
  EXPECT_LT((top.normal - Eigen::Vector3f::UnitZ()).norm(), 1e-5f);
  const RayHit s = caster.intersect(Ray{Eigen::Vector3f(10, 0, 8), -Eigen::Vector3f::UnitZ()});
  ASSERT_EQ(s.surface_id, 1);
  EXPECT_NEAR(s.distance_m, 6.0f, 1e-3f);
}

std::vector<Ray> random_rays(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Ray> rays(n);
  for (Ray& r : rays) {
    r.origin = Eigen::Vector3f(-6.0f, 0.0f, 1.0f) + 0.2f * Eigen::Vector3f(u(rng), u(rng), u(rng));
    r.direction = Eigen::Vector3f(1.0f, 0.5f * u(rng), 0.4f * u(rng)).normalized();
  }
  return rays;
}

TEST(RayCaster, QueryModesAgreeWithSingleRays) {
  const Scene scene = Scene::load(test::shipped_scene("hall"));
  const std::vector<Ray> rays = random_rays(1000 + 7, 3);  // not a multiple of 16
  std::vector<RayHit> reference(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) reference[i] = RayCaster(scene).intersect(rays[i]);
  for (RayQueryMode mode : {RayQueryMode::kSingle, RayQueryMode::kPacket16, RayQueryMode::kStream}) {
    RayCasterConfig config;
    config.query_mode = mode;
    const RayCaster caster(scene, config);
    std::vector<RayHit> hits(rays.size());
    caster.intersect(rays, hits);
    std::size_t hit_count = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(hits[i].surface_id, reference[i].surface_id) << i;
      if (!hits[i].hit()) continue;
      ++hit_count;
      EXPECT_NEAR(hits[i].distance_m, reference[i].distance_m, 1e-4f);
      EXPECT_EQ(hits[i].triangle_id, reference[i].triangle_id);
    }
    EXPECT_GT(hit_count, rays.size() / 2);
  }
  std::vector<RayHit> wrong(3);
  EXPECT_THROW(RayCaster(scene).intersect(rays, wrong), std::invalid_argument);
}

// The one-origin batch (a camera's pixels) has its own packet loop, with the origin lanes written once: its
// hits must be those of the same rays given one by one as Ray{origin, direction} to the general batch, bit
// for bit (the thermal frames must not change by a speed-up), whatever the query mode; and so must those of
// its sensor-frame form, against rotating the rays first.
TEST(RayCaster, OneOriginBatchIsBitIdenticalToTheRayBatch) {
  const Scene scene = Scene::load(test::shipped_scene("hall"));
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const Eigen::Vector3f origin(-6.0f, 0.3f, 1.6f);
  const Eigen::Matrix3f R =
      Eigen::AngleAxisf(0.3f, Eigen::Vector3f(0.2f, -0.3f, 1.0f).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3f> directions(4096 + 5);  // a tail packet of 5
  std::vector<Ray> rays(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i) {
    directions[i] = Eigen::Vector3f(1.0f, 0.8f * u(rng), 0.6f * u(rng)).normalized();
    rays[i] = {origin, directions[i]};
  }
  for (RayQueryMode mode : {RayQueryMode::kSingle, RayQueryMode::kPacket16, RayQueryMode::kStream}) {
    RayCasterConfig config;
    config.query_mode = mode;
    const RayCaster caster(scene, config);
    std::vector<RayHit> from_origin(directions.size()), from_rays(directions.size());
    caster.intersect(origin, directions, from_origin, 30.0f);
    caster.intersect(rays, from_rays, 30.0f);
    // The sensor-frame form, which rotates as it casts: the same world directions and hits as rotating first.
    std::vector<Eigen::Vector3f> world(directions.size()), rotated_first(directions.size());
    std::vector<RayHit> from_sensor(directions.size()), from_rotated(directions.size());
    for (std::size_t i = 0; i < directions.size(); ++i) rotated_first[i] = R * directions[i];
    caster.intersect(origin, R, directions, world, from_sensor, 30.0f);
    caster.intersect(origin, rotated_first, from_rotated, 30.0f);
    std::size_t hit_count = 0;
    for (std::size_t i = 0; i < directions.size(); ++i) {
      ASSERT_EQ(world[i], rotated_first[i]) << i;
      const RayHit &c = from_sensor[i], &e = from_rotated[i];
      ASSERT_EQ(c.surface_id, e.surface_id) << i;
      ASSERT_EQ(c.triangle_id, e.triangle_id) << i;
      ASSERT_EQ(c.distance_m, e.distance_m) << i;
      ASSERT_EQ(c.point, e.point) << i;
      ASSERT_EQ(c.normal, e.normal) << i;
      const RayHit &a = from_origin[i], &b = from_rays[i];
      ASSERT_EQ(a.surface_id, b.surface_id) << i;
      ASSERT_EQ(a.triangle_id, b.triangle_id) << i;
      // Bit for bit: == on floats (inf == inf for the misses).
      ASSERT_EQ(a.distance_m, b.distance_m) << i;
      ASSERT_EQ(a.point, b.point) << i;
      ASSERT_EQ(a.normal, b.normal) << i;
      hit_count += a.hit();
    }
    EXPECT_GT(hit_count, directions.size() / 4);
    EXPECT_LT(hit_count, directions.size());  // misses are compared too
  }
}

// The shadow batch (16-ray packets, not flagged coherent: Embree's coherent traversal answered some rays
// differently) gives the answers of single rays.
TEST(RayCaster, OcclusionBatchAgreesWithSingleRays) {
  const Scene scene = Scene::load(test::shipped_scene("hall"));
  const std::vector<Ray> rays = random_rays(2000 + 3, 5);
  const RayCaster caster(scene);
  std::vector<std::uint8_t> blocked(rays.size());
  caster.occluded(rays, blocked, 20.0f, true);
  std::size_t blocked_count = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(blocked[i] != 0, caster.occluded(rays[i], 20.0f, true)) << i;
    blocked_count += blocked[i];
  }
  EXPECT_GT(blocked_count, 0u);
  EXPECT_LT(blocked_count, rays.size());
}

// A unit cube as OBJ (1-based, quads) and as PLY (0-based triangles), both wound outwards.
const char* kCubeObj = R"(v -0.5 -0.5 -0.5
v 0.5 -0.5 -0.5
v -0.5 0.5 -0.5
v 0.5 0.5 -0.5
v -0.5 -0.5 0.5
v 0.5 -0.5 0.5
v -0.5 0.5 0.5
v 0.5 0.5 0.5
f 1 3 4 2
f 5 6 8 7
f 1 2 6 5
f 3 7 8 4
f 1 5 7 3
f 2 4 8 6
)";

std::string cube_ply() {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 8; ++i)
    s += std::string((i & 1) ? "0.5 " : "-0.5 ") + ((i & 2) ? "0.5 " : "-0.5 ") + ((i & 4) ? "0.5\n" : "-0.5\n");
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s += "3 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + "\n";
    s += "3 " + std::to_string(q[0]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
  }
  return s;
}

TEST(RayCaster, ObjAndPlyMeshesHitLikeThePrimitive) {
  write_file("meshes/cube.obj", kCubeObj);
  write_file("meshes/cube.ply", cube_ply());
  // The same 2 x 3 x 1.5 box, pitched and yawed, three ways: primitive, OBJ scaled, PLY scaled. A mesh's
  // scale is uniform, so the primitive is a cube too here.
  const std::string pose = "position_m: [0, 0, 1], rotation_deg: [10, 20, 30]";
  for (const char* mesh : {"meshes/cube.obj", "meshes/cube.ply"}) {
    const Scene prim = scene_from("prim.yaml", "surfaces:\n  - {name: b, material: stone, shape: box, size_m: "
                                               "[1.5, 1.5, 1.5], " + pose + "}\n");
    const Scene meshed = scene_from("meshed.yaml", std::string("surfaces:\n  - {name: b, material: stone, shape: "
                                                               "mesh, file: ") + mesh + ", scale: 1.5, " + pose + "}\n");
    const RayCaster a(prim), b(meshed);
    const std::vector<Ray> rays = random_rays(500, 11);
    std::vector<RayHit> ha(rays.size()), hb(rays.size());
    a.intersect(rays, ha);
    b.intersect(rays, hb);
    std::size_t hits = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(ha[i].hit(), hb[i].hit()) << mesh << " ray " << i;
      if (!ha[i].hit()) continue;
      ++hits;
      EXPECT_NEAR(ha[i].distance_m, hb[i].distance_m, 1e-4f) << mesh;
      EXPECT_LT((ha[i].normal - hb[i].normal).norm(), 1e-4f) << mesh;
      // Outward: the normal faces back at the ray.
      EXPECT_LT(hb[i].normal.dot(rays[i].direction), 0.0f) << mesh;
    }
    EXPECT_GT(hits, 50u) << mesh;
  }
}

TEST(RayCaster, OcclusionMatchesIntersection) {
  const Scene scene = Scene::load(test::shipped_scene("overpass"));
  const RayCaster caster(scene);
  const std::vector<Ray> rays = random_rays(333, 5);
  std::vector<std::uint8_t> blocked(rays.size());
  caster.occluded(rays, blocked, 30.0f);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayHit h = caster.intersect(rays[i], 30.0f);
    EXPECT_EQ(blocked[i] != 0, h.hit()) << i;
    EXPECT_EQ(caster.occluded(rays[i], 30.0f), h.hit()) << i;
  }
  // Straight up from under the deck: blocked; from beside it: open sky.
  EXPECT_TRUE(caster.occluded(Ray{Eigen::Vector3f(0, 0, 1), Eigen::Vector3f::UnitZ()}));
  EXPECT_FALSE(caster.occluded(Ray{Eigen::Vector3f(20, 0, 1), Eigen::Vector3f::UnitZ()}));
}

TEST(RayCaster, ConcurrentQueriesGiveTheSingleThreadAnswers) {
  const Scene scene = Scene::load(test::shipped_scene("overpass"));
  const RayCaster caster(scene);
  const std::vector<Ray> rays = random_rays(4000, 9);
  std::vector<RayHit> reference(rays.size());
  caster.intersect(rays, reference);
  constexpr int kThreads = 4;
  std::vector<std::vector<RayHit>> results(kThreads, std::vector<RayHit>(rays.size()));
  std::vector<std::vector<std::uint8_t>> blocked(kThreads, std::vector<std::uint8_t>(rays.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 3; ++repeat) {
        caster.intersect(rays, results[static_cast<std::size_t>(t)]);
        caster.occluded(rays, blocked[static_cast<std::size_t>(t)]);
      }
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t)
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(results[static_cast<std::size_t>(t)][i].surface_id, reference[i].surface_id);
      ASSERT_EQ(results[static_cast<std::size_t>(t)][i].distance_m, reference[i].distance_m);
      ASSERT_EQ(blocked[static_cast<std::size_t>(t)][i] != 0, reference[i].hit());
    }
}

TEST(RayCaster, ClosestPointAgreesWithAHandProjection) {
  const Scene scene = scene_from("closest.yaml", R"(surfaces:
  - {name: ground, material: stone, shape: plane, size_m: [10, 10]}
  - {name: b, material: cold, shape: box, size_m: [1, 1, 1], position_m: [0, 0, 3]}
)");
  const RayCaster caster(scene);
  // Above the plane, far from the box: the foot of the perpendicular.
  auto c = caster.closest_point(Eigen::Vector3f(2.0f, -3.0f, 0.4f), 1.0f);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->surface_id, 0);
  EXPECT_LT((c->point - Eigen::Vector3f(2.0f, -3.0f, 0.0f)).norm(), 1e-6f);
  EXPECT_NEAR(c->distance_m, 0.4f, 1e-6f);
  EXPECT_LT((c->normal - Eigen::Vector3f::UnitZ()).norm(), 1e-6f);
  // Beside the box's corner edge: the nearest point is on the edge.
  c = caster.closest_point(Eigen::Vector3f(0.8f, 0.9f, 3.1f), 1.0f);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->surface_id, 1);
  EXPECT_LT((c->point - Eigen::Vector3f(0.5f, 0.5f, 3.1f)).norm(), 1e-5f);
  EXPECT_NEAR(c->distance_m, 0.5f, 1e-5f);
  // Nothing within the radius.
  EXPECT_FALSE(caster.closest_point(Eigen::Vector3f(0.0f, 0.0f, 1.5f), 0.5f));
  EXPECT_FALSE(caster.closest_point(Eigen::Vector3f(NAN, 0.0f, 1.5f), 0.5f));
}

}  // namespace
}  // namespace thermolio::sim
