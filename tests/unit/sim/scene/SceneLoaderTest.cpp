// Scene files: both shipped scenes load with the geometry GEOMETRY.md fixes, and every kind of bad input is
// refused with a message naming the file and the key.
#include <gtest/gtest.h>

#include <string>

#include "sim/scene/Scene.hpp"
#include "sim/scene/SceneError.hpp"
#include "sim/scene/SceneLoader.hpp"
#include "tests/unit/sim/scene/SceneTestFiles.hpp"

namespace thermolio::sim {
namespace {

using test::basic_materials;
using test::write_file;

TEST(SceneLoader, ShippedOverpassHasTheAgreedGeometry) {
  const Scene scene = Scene::load(test::shipped_scene("overpass"));
  EXPECT_EQ(scene.name(), "overpass");
  EXPECT_NEAR(scene.description().location.latitude_deg, 31.3, 1e-9);
  const auto deck = scene.surface_id("deck");
  ASSERT_TRUE(deck);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = Eigen::Vector3f::Constant(-1e9f);
  for (const auto& v : scene.mesh(*deck).vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3f(-1.5f, -14.0f, 5.0f), 1e-5f)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(1.5f, 14.0f, 5.6f), 1e-5f)) << hi.transpose();
  // Meshes from both shipped formats are in: 15 PLY posts per side, 3 OBJ crowns per side.
  const auto posts = scene.surface_id("posts_east");
  const auto crowns = scene.surface_id("crowns_west");
  ASSERT_TRUE(posts && crowns);
  EXPECT_EQ(scene.mesh(*posts).triangles.size(), 15u * 24u);
  EXPECT_EQ(scene.mesh(*crowns).triangles.size(), 3u * 320u);
  EXPECT_GE(scene.description().defects.size(), 8u);
  EXPECT_EQ(scene.description().shade_regions.size(), 1u);
  std::cout << "overpass: " << scene.surface_count() << " surfaces, " << scene.triangle_count() << " triangles\n";
}

TEST(SceneLoader, ShippedHallHasTheAgreedGeometry) {
  const Scene scene = Scene::load(test::shipped_scene("hall"));
  const auto facade = scene.surface_id("facade");
  ASSERT_TRUE(facade);
  float min_x = 1e9f;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = Eigen::Vector3f::Constant(-1e9f);
  for (const auto& v : scene.mesh(*facade).vertices) {
    min_x = std::min(min_x, v.x());
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_NEAR(min_x, 12.0f, 1e-5f);
  EXPECT_NEAR(lo.y(), -18.0f, 1e-5f);
  EXPECT_NEAR(hi.y(), 18.0f, 1e-5f);
  EXPECT_NEAR(hi.z(), 9.0f, 1e-5f);
  for (const char* name : {"door", "stair", "ramp", "windows_2", "ground"}) EXPECT_TRUE(scene.surface_id(name)) << name;
  // The stair mesh (OBJ) stands in front of the door, x in [9, 12].
  for (const auto& v : scene.mesh(*scene.surface_id("stair")).vertices) {
    EXPECT_GE(v.x(), 9.0f);
    EXPECT_LE(v.x(), 12.0f);
  }
  EXPECT_TRUE(scene.material_of(*scene.surface_id("door")).specular);
}

TEST(SceneLoader, ResolvesShippedNames) {
  EXPECT_EQ(resolve_scene_path("my/own.yaml"), "my/own.yaml");
  const std::string p = resolve_scene_path("hall");
  EXPECT_TRUE(p.ends_with("sim/scenes/hall.yaml")) << p;
}

struct BadCase {
  const char* label;
  std::string body;     // appended after the name and materials
  std::string key;      // the key the error must name
  std::string message;  // a fragment of the message
};

std::string good_surface() { return "surfaces:\n  - {name: s, material: stone, shape: box, size_m: [1, 1, 1]}\n"; }

TEST(SceneLoader, BadFilesNameTheFileAndTheKey) {
  const std::vector<BadCase> cases = {
      {"unknown top key", good_surface() + "colour: red\n", "colour", "unknown key"},
      {"unknown surface key", "surfaces:\n  - {name: s, material: stone, shape: box, size_m: [1, 1, 1], sise: 2}\n",
       "surfaces[0].sise", "unknown key"},
      {"wrong type", "surfaces:\n  - {name: s, material: stone, shape: box, size_m: [1, one, 1]}\n",
       "surfaces[0].size_m[1]", "not a number"},
      {"wrong list length", "surfaces:\n  - {name: s, material: stone, shape: box, size_m: [1, 1]}\n",
       "surfaces[0].size_m", "3 numbers"},
      {"out of range", "surfaces:\n  - {name: s, material: stone, shape: cylinder, radius_m: 1, height_m: 1, "
                       "segments: 2}\n",
       "surfaces[0].segments", "out of range"},
      {"missing mesh", "surfaces:\n  - {name: s, material: stone, shape: mesh, file: nowhere/post.ply}\n",
       "surfaces[0].file", "not found"},
      {"unknown material", "surfaces:\n  - {name: s, material: gold, shape: box, size_m: [1, 1, 1]}\n",
       "surfaces[0].material", "unknown material"},
      {"unknown shape", "surfaces:\n  - {name: s, material: stone, shape: torus}\n", "surfaces[0].shape",
       "one of: box, plane, cylinder, sphere, mesh"},
      {"missing key", "surfaces:\n  - {name: s, shape: box, size_m: [1, 1, 1]}\n", "surfaces[0].material",
       "missing"},
      {"duplicate surface", good_surface() + "  - {name: s, material: stone, shape: box, size_m: [1, 1, 1]}\n",
       "surfaces[1].name", "used twice"},
      {"defect on unknown surface",
       good_surface() + "defects:\n  - {kind: crack, surface: t, from_m: [0,0,0], to_m: [1,0,0], delta_t_c: -1}\n",
       "defects[0].surface", "unknown surface"},
      {"unknown defect kind",
       good_surface() + "defects:\n  - {kind: rust, surface: s, centre_m: [0,0,0], radius_m: 1, delta_t_c: -1}\n",
       "defects[0].kind", "one of: moisture, crack, delamination"},
      {"bad curve hour", good_surface() + "ambient_temperature_c: [[25, 20]]\n", "ambient_temperature_c[0]",
       "out of range"},
      {"repeated curve hour", good_surface() + "sky_temperature_c: [[3, 10], [3, 12]]\n", "sky_temperature_c[1]",
       "twice"},
      {"shade box inverted",
       good_surface() + "shade_regions:\n  - {name: r, min_m: [0, 0, 0], max_m: [1, -1, 1]}\n",
       "shade_regions[0].max_m", "must exceed"},
      {"location out of range", good_surface() + "location: {latitude_deg: 95}\n", "location.latitude_deg",
       "out of range"},
      {"key of another shape", "surfaces:\n  - {name: s, material: stone, shape: box, size_m: [1, 1, 1], caps: true}\n",
       "surfaces[0].caps", "unknown key for shape box"},
      {"plane with a box's size", "surfaces:\n  - {name: s, material: stone, shape: plane, size_m: [1, 1, 1]}\n",
       "surfaces[0].size_m", "2 numbers"},
      {"repeat without its step", "surfaces:\n  - {name: s, material: stone, shape: box, size_m: [1, 1, 1], "
                                  "repeat: {count: 2}}\n",
       "surfaces[0].repeat.step_m", "missing"},
      {"patch with a line",
       good_surface() + "defects:\n  - {kind: moisture, surface: s, centre_m: [0,0,0], to_m: [1,0,0], radius_m: 1, "
                        "delta_t_c: -1}\n",
       "defects[0].centre_m", "either centre_m or from_m and to_m"},
      {"crack with a radius",
       good_surface() + "defects:\n  - {kind: crack, surface: s, from_m: [0,0,0], to_m: [1,0,0], radius_m: 1, "
                        "delta_t_c: -1}\n",
       "defects[0].radius_m", "unknown key for a crack"},
  };
  for (const BadCase& c : cases) {
    const std::string path = write_file(std::string("bad_") + std::to_string(&c - cases.data()) + ".yaml",
                                        "name: bad\n" + basic_materials() + c.body);
    try {
      (void)Scene::load(path);
      ADD_FAILURE() << c.label << ": no error";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file(), path) << c.label;
      EXPECT_EQ(e.key(), c.key) << c.label << ": " << e.what();
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << c.label << ": " << what;
      EXPECT_NE(what.find("'" + c.key + "'"), std::string::npos) << c.label << ": " << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << c.label << ": " << what;
    }
  }
}

TEST(SceneLoader, DefectsOffTheirSurfaceAreRefused) {
  const std::string path = write_file("off_surface.yaml", "name: o\n" + basic_materials() + good_surface() +
                                                              "  - {name: far, material: stone, shape: box, size_m: [1, 1, 1], position_m: [5, 0, 0]}\n"
                                                              "defects:\n"
                                                              "  - {kind: moisture, surface: s, centre_m: [0, 0, 0.5], radius_m: 0.2, delta_t_c: -1}\n"
                                                              "  - {kind: crack, surface: s, from_m: [0.5, 0, 0], to_m: [4.5, 0, 0], delta_t_c: -1}\n");
  try {
    (void)Scene::load(path);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    // The first defect is on the box's top face; the crack's far end is 4 m from it (it lies on the other box).
    EXPECT_EQ(e.key(), "defects[1]") << e.what();
    EXPECT_NE(std::string(e.what()).find("4.000 m from surface 's'"), std::string::npos) << e.what();
  }
}

TEST(SceneLoader, MaterialValuesOutOfRangeAreRefused) {
  const std::string path = write_file("bad_material.yaml", R"(name: m
materials:
  shiny: {emissivity: 1.5, reflectivity: 0.2, temperature_c: 20}
surfaces:
  - {name: s, material: shiny, shape: box, size_m: [1, 1, 1]}
)");
  try {
    (void)Scene::load(path);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "materials.shiny.emissivity") << e.what();
  }
}

TEST(SceneLoader, UnreadableMeshAndNotYaml) {
  write_file("broken.obj", "this is not an obj file\nf 1 2\n");
  const std::string scene = write_file("broken_mesh.yaml", "name: b\n" + basic_materials() +
                                                               "surfaces:\n  - {name: s, material: stone, shape: "
                                                               "mesh, file: broken.obj}\n");
  try {
    (void)Scene::load(scene);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "surfaces[0].file") << e.what();
  }
  const std::string not_yaml = write_file("not_yaml.yaml", "name: [unclosed\n");
  EXPECT_THROW((void)Scene::load(not_yaml), SceneError);
  EXPECT_THROW((void)Scene::load("/nonexistent/scene.yaml"), SceneError);
}

}  // namespace
}  // namespace thermolio::sim
