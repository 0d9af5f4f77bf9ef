// The temperature field against independent truth: the sun where spherical astronomy puts it, shadows where
// the geometry puts them, defect contrasts with the configured size and sign, and the ground-truth query
// returning what a direct sample does.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/scene/DiurnalCurve.hpp"
#include "sim/scene/SolarPosition.hpp"
#include "sim/scene/TemperatureField.hpp"
#include "tests/unit/sim/scene/SceneTestFiles.hpp"

namespace thermolio::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(DiurnalCurve, PassesThroughItsPointsPeriodicallyWithoutOvershoot) {
  const DiurnalCurve c({{15.0, 33.0}, {5.0, 26.0}, {22.0, 28.0}});
  EXPECT_NEAR(c.at(5.0), 26.0, 1e-12);
  EXPECT_NEAR(c.at(15.0), 33.0, 1e-12);
  EXPECT_NEAR(c.at(22.0), 28.0, 1e-12);
  EXPECT_NEAR(c.at(29.0), 26.0, 1e-12);   // wraps
  EXPECT_NEAR(c.at(-9.0), 33.0, 1e-12);
  // Continuous through midnight, and monotone pieces never leave the range of their end points.
  EXPECT_NEAR(c.at(23.999999), c.at(0.0), 1e-4);
  for (double h = 5.0; h < 15.0; h += 0.25) EXPECT_LE(c.at(h), c.at(h + 0.25) + 1e-12);
  EXPECT_GE(c.minimum(), 26.0 - 1e-9);
  EXPECT_LE(c.maximum(), 33.0 + 1e-9);
  EXPECT_GT(c.mean(), 26.0);
  EXPECT_LT(c.mean(), 33.0);
  EXPECT_EQ(DiurnalCurve(4.5).at(13.0), 4.5);
  EXPECT_THROW(DiurnalCurve(std::vector<DiurnalCurve::Point>{}), std::invalid_argument);
  EXPECT_THROW(DiurnalCurve({{24.0, 1.0}}), std::invalid_argument);
}

SiteLocation suzhou() { return SiteLocation{}; }

TEST(SolarPosition, NoonElevationMatchesTheDeclinationFormula) {
  const SiteLocation l = suzhou();
  const double noon = solar_noon_h(l);
  // Suzhou is 0.7 deg east of the UTC+8 meridian (-2.8 min) and the equation of time on 19 July is about
  // -6.3 min: solar noon near 12:03.5 China Standard Time.
  EXPECT_NEAR(noon, 12.0 + 3.5 / 60.0, 1.0 / 60.0);
  const SunPosition s = solar_position(l, noon);
  // Cooper's declination, an independent formula: 23.45 sin(360/365 (284 + n)).
  const double cooper_deg = 23.45 * std::sin(360.0 / 365.0 * (284 + l.day_of_year) * kDeg);
  EXPECT_NEAR(s.declination_deg, cooper_deg, 0.5);
  EXPECT_NEAR(s.elevation_deg, 90.0 - l.latitude_deg + s.declination_deg, 0.05);
  // 90 - 31.3 + 20.84 (the almanac's declination at 04:00 UT on 19 July 2026; Cooper's 20.8 agrees).
  EXPECT_NEAR(s.elevation_deg, 79.54, 0.1);
  EXPECT_NEAR(s.azimuth_deg, 180.0, 0.5);  // due south at noon, north of the tropic
  // The highest point of the day is at solar noon.
  EXPECT_GT(s.elevation_deg, solar_position(l, noon - 0.1).elevation_deg);
  EXPECT_GT(s.elevation_deg, solar_position(l, noon + 0.1).elevation_deg);
  EXPECT_NEAR(s.relative_irradiance, 1.0, 0.03);
}

TEST(SolarPosition, SunriseAndSunsetAtTheHourAngleOfTheHorizon) {
  const SiteLocation l = suzhou();
  const double noon = solar_noon_h(l);
  const double decl = solar_position(l, noon).declination_deg * kDeg;
  // cos H0 = -tan(lat) tan(decl), no refraction.
  const double half_day_h = std::acos(-std::tan(l.latitude_deg * kDeg) * std::tan(decl)) / kDeg / 15.0;
  EXPECT_NEAR(solar_position(l, noon - half_day_h).elevation_deg, 0.0, 0.5);
  EXPECT_NEAR(solar_position(l, noon + half_day_h).elevation_deg, 0.0, 0.5);
  const SunPosition morning = solar_position(l, 9.0);
  EXPECT_GT(morning.azimuth_deg, 60.0);
  EXPECT_LT(morning.azimuth_deg, 110.0);  // east in the morning
  EXPECT_GT(morning.direction_world.x(), 0.0);  // world x is east by default
  EXPECT_LT(solar_position(l, 22.17).elevation_deg, -10.0);
  EXPECT_EQ(solar_position(l, 22.17).relative_irradiance, 0.0);
  // Rotating the world: with world x pointing north, the morning sun's x component is the north one.
  SiteLocation north = l;
  north.world_x_bearing_deg = 0.0;
  const SunPosition m2 = solar_position(north, 9.0);
  EXPECT_NEAR(m2.direction_world.x(), std::cos(morning.azimuth_deg * kDeg) * std::cos(morning.elevation_deg * kDeg),
              1e-9);
  EXPECT_NEAR(m2.direction_world.y(), -morning.direction_world.x(), 1e-9);
  EXPECT_THROW(solar_position(SiteLocation{95.0}, 12.0), std::invalid_argument);
}

// A stone table top at 3 m over a cold ground plane, a wall with defects, lit at noon.
const char* kTestScene = R"(
location: {latitude_deg: 31.3, longitude_deg: 120.7, day_of_year: 200, utc_offset_h: 8}
materials:
  ground:
    emissivity: 0.95
    reflectivity: 0.3
    temperature_c: 30
    sun_response_c: 20
  wall:
    emissivity: 0.92
    reflectivity: 0.35
    temperature_c: [[5, 24], [15, 34], [22, 27]]
    sun_response_c: 12
surfaces:
  - {name: ground, material: ground, shape: plane, size_m: [100, 100]}
  - {name: table, material: ground, shape: box, size_m: [4, 4, 0.1], position_m: [0, 0, 3]}
  - {name: wall, material: wall, shape: plane, size_m: [6, 6], position_m: [20, 0, 3], rotation_deg: [0, -90, 0]}
  - {name: shaded_area, material: ground, shape: plane, size_m: [2, 2], position_m: [-20, 0, 0.5]}
defects:
  - {kind: moisture, surface: wall, centre_m: [20, 0, 3], radius_m: 0.5, edge_softness_m: 0.2, delta_t_c: -2.0}
  - {kind: crack, surface: wall, from_m: [20, -2, 1], to_m: [20, -2, 2], width_m: 0.02, edge_softness_m: 0.01, delta_t_c: -0.8}
  - {kind: delamination, surface: wall, centre_m: [20, 2, 4.5], radius_m: 0.3, delta_t_c: 1.5, normal: [-1, 0, 0]}
  - {kind: moisture, surface: wall, centre_m: [20, 2, 1.5], radius_m: 0.3, delta_t_c: -1.0, normal: [1, 0, 0]}
shade_regions:
  - {name: awning, min_m: [-21, -1, 0], max_m: [-19, 1, 1], hours: [10, 14], sun_fraction: 0.25}
  - {name: night_region, min_m: [30, 30, -1], max_m: [40, 40, 1], hours: [23, 1], fade_h: 0.5}
)";

struct Fixture {
  Scene scene;
  RayCaster caster;
  TemperatureField field;
  explicit Fixture(const std::string& text)
      : scene(Scene::load(test::write_file("field.yaml", "name: field\n" + text))), caster(scene), field(scene, caster) {}
};

TEST(TemperatureField, PointUnderTheTableIsShadedAndInTheOpenSunlit) {
  Fixture f(kTestScene);
  const double noon = solar_noon_h(f.scene.description().location);
  const TemperatureField::Snapshot s = f.field.at(noon);
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  const SurfaceSample under = s.sample(0, Eigen::Vector3f(0.1f, 0.2f, 0.0f), up);
  EXPECT_EQ(under.sun_fraction, 0.0f);
  EXPECT_NEAR(under.temperature_c, 30.0, 1e-4);  // curve only
  const SurfaceSample open = s.sample(0, Eigen::Vector3f(8.0f, 8.0f, 0.0f), up);
  EXPECT_EQ(open.sun_fraction, 1.0f);
  const double cos_incidence = std::sin(s.sun().elevation_deg * kDeg);
  EXPECT_NEAR(open.temperature_c, 30.0 + 20.0 * s.sun().relative_irradiance * cos_incidence, 1e-4);
  // The table top itself is in the sun; the wall (facing -x = west) is not lit before noon ...
  EXPECT_GT(s.sample(1, Eigen::Vector3f(0, 0, 3.05f), up).sun_fraction, 0.99);
  // ... and the shade region lets a quarter of the sun through, only between 10 and 14 h.
  const SurfaceSample dappled = s.sample(3, Eigen::Vector3f(-20.0f, 0.0f, 0.5f), up);
  EXPECT_NEAR(dappled.sun_fraction, 0.25, 1e-9);
  EXPECT_NEAR(dappled.temperature_c - 30.0, 0.25 * (open.temperature_c - 30.0), 1e-4);
  EXPECT_NEAR(f.field.at(15.0).sample(3, Eigen::Vector3f(-20.0f, 0.0f, 0.5f), up).sun_fraction, 1.0, 1e-9);
  // At night nothing is lit and nobody casts shadow rays.
  EXPECT_NEAR(f.field.at(22.17).sample(0, Eigen::Vector3f(8.0f, 8.0f, 0.0f), up).temperature_c, 30.0, 1e-9);
}

TEST(TemperatureField, ShadeRegionFadesInAndOut) {
  // hours [11.5, 13.5], fade 0.5 h.
  Fixture g(std::string(R"(
materials:
  ground: {emissivity: 0.95, reflectivity: 0.3, temperature_c: 30, sun_response_c: 20}
surfaces:
  - {name: ground, material: ground, shape: plane, size_m: [100, 100]}
shade_regions:
  - {name: cloud, min_m: [-1, -1, -1], max_m: [1, 1, 1], hours: [11.5, 13.5], sun_fraction: 0.2, fade_h: 0.5}
)"));
  auto fraction = [&](double h) {
    return g.field.at(h).sample(0, Eigen::Vector3f(0, 0, 0), Eigen::Vector3f::UnitZ()).sun_fraction;
  };
  EXPECT_NEAR(fraction(11.4), 1.0, 1e-6);
  EXPECT_NEAR(fraction(11.75), 0.6, 1e-5);  // half way in: 1 - 0.5 * (1 - 0.2)
  EXPECT_NEAR(fraction(12.5), 0.2, 1e-6);
  EXPECT_NEAR(fraction(13.25), 0.6, 1e-5);
  EXPECT_NEAR(fraction(13.6), 1.0, 1e-6);
  EXPECT_NEAR(fraction(12.0) , 0.2, 1e-6);
}

TEST(TemperatureField, BatchSamplingEqualsOneByOne) {
  Fixture f(kTestScene);
  const TemperatureField::Snapshot s = f.field.at(12.75);
  std::vector<Eigen::Vector3f> dirs;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 13; ++j)
      dirs.push_back(Eigen::Vector3f(std::cos(i * 0.157f) * 0.8f, std::sin(i * 0.157f) * 0.8f, -0.1f - 0.1f * j).normalized());
  std::vector<RayHit> hits(dirs.size());
  f.caster.intersect(Eigen::Vector3f(1.0f, 0.5f, 2.0f), dirs, hits);
  std::vector<SurfaceSample> batch(hits.size());
  s.sample(hits, batch);
  int shaded = 0, lit = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const SurfaceSample one = s.sample(hits[i]);
    EXPECT_NEAR(batch[i].temperature_c, one.temperature_c, 1e-4) << i;
    EXPECT_EQ(batch[i].surface_id, one.surface_id);
    if (hits[i].hit() && hits[i].surface_id == 0) (one.sun_fraction == 0.0f ? shaded : lit)++;
  }
  EXPECT_GT(shaded, 10);  // the table's shadow is in view
  EXPECT_GT(lit, 10);
  EXPECT_NEAR(s.sample(RayHit{}).temperature_c, s.sky_temperature_c(), 1e-4);
}

TEST(TemperatureField, DefectContrastAtTheCentreAndNoneBeyondTheEdge) {
  Fixture f(kTestScene);
  const TemperatureField::Snapshot s = f.field.at(10.0);  // wall in shade in the morning
  const Eigen::Vector3f n(-1, 0, 0);
  const double base = s.material_temperature_c(1);
  auto t = [&](float y, float z) { return s.sample(2, Eigen::Vector3f(20.0f, y, z), n).temperature_c - base; };
  EXPECT_NEAR(t(0.0f, 3.0f), -2.0, 1e-4);     // moisture centre
  EXPECT_NEAR(t(0.39f, 3.0f), -2.0, 1e-4);    // inside the soft edge's start (0.5 - 0.1)
  EXPECT_NEAR(t(0.5f, 3.0f), -1.0, 1e-4);     // half way through the edge
  EXPECT_NEAR(t(0.0f, 3.61f), 0.0, 1e-4);     // beyond 0.5 + 0.1
  EXPECT_LT(t(0.45f, 3.0f), t(0.55f, 3.0f));  // falls off monotonically
  // Crack (1 cm half width, 1 cm soft edge): full on the line, nothing 2 cm off it, nothing past its end.
  EXPECT_NEAR(t(-2.0f, 1.5f), -0.8, 1e-4);
  EXPECT_NEAR(t(-2.0f + 0.004f, 1.5f), -0.8, 1e-4);
  EXPECT_NEAR(t(-2.0f + 0.02f, 1.5f), 0.0, 1e-4);
  EXPECT_NEAR(t(-2.0f, 2.02f), 0.0, 1e-4);
  // A defect tied to the other face (normal +x) does not show on this one.
  EXPECT_NEAR(t(2.0f, 1.5f), 0.0, 1e-4);
  // (the back face is in the morning sun: compare with a point of that face away from the patch)
  EXPECT_NEAR(s.sample(2, Eigen::Vector3f(20.0f, 2.0f, 1.5f), -n).temperature_c -
                  s.sample(2, Eigen::Vector3f(20.0f, 2.0f, 2.5f), -n).temperature_c,
              -1.0, 1e-4);
}

TEST(TemperatureField, DelaminationWarmAtNoonColdAtNightFadingInBetween) {
  Fixture f(kTestScene);
  const Eigen::Vector3f n(-1, 0, 0), centre(20.0f, 2.0f, 4.5f);
  auto contrast = [&](double h) {
    const TemperatureField::Snapshot s = f.field.at(h);
    return s.sample(2, centre, n).temperature_c - s.sample(2, Eigen::Vector3f(20.0f, 2.0f, 5.5f), n).temperature_c;
  };
  EXPECT_GT(contrast(12.75), 0.5);
  EXPECT_LT(contrast(22.17), -0.3);
  EXPECT_NEAR(contrast(15.0), 1.5, 1e-4);  // at the curve's warmest point: the full delta_t_c
  EXPECT_NEAR(contrast(5.0), -1.5, 1e-4);  // at its coldest: the full contrast, reversed
  // The wall curve crosses its daily mean once in the morning and once in the evening: contrast ~0 there.
  const DiurnalCurve& curve = f.scene.description().materials[1].temperature_c;
  double crossing = 0.0;
  for (double h = 5.0; h < 15.0; h += 1e-3)
    if (curve.at(h) >= curve.mean()) {
      crossing = h;
      break;
    }
  EXPECT_NEAR(contrast(crossing), 0.0, 0.01);
  EXPECT_GT(std::abs(contrast(12.75)), 10.0 * std::abs(contrast(crossing)));
}

TEST(TemperatureField, TrueTemperatureOfAnyPointIsTheNearestSurfaceSample) {
  Fixture f(kTestScene);
  const double hour = 16.02;  // afternoon sun on the west-facing wall
  // 3 cm in front of the wall, near the moisture patch's edge.
  const Eigen::Vector3f p(19.97f, 0.45f, 3.1f);
  const auto truth = f.field.true_temperature(p, hour, 0.05f);
  ASSERT_TRUE(truth);
  EXPECT_EQ(truth->where.surface_id, 2);
  EXPECT_LT((truth->where.point - Eigen::Vector3f(20.0f, 0.45f, 3.1f)).norm(), 1e-4f);
  const SurfaceSample direct = f.field.sample(2, Eigen::Vector3f(20.0f, 0.45f, 3.1f), Eigen::Vector3f(-1, 0, 0), hour);
  EXPECT_NEAR(truth->sample.temperature_c, direct.temperature_c, 1e-4);
  EXPECT_GT(direct.sun_fraction, 0.99);  // it is lit, so the sun term is part of what agreed
  EXPECT_FALSE(f.field.true_temperature(Eigen::Vector3f(10.0f, 0.0f, 8.0f), hour, 0.05f));
  // Same answer from the hit of a ray cast at that point.
  const RayHit h = f.caster.intersect(Ray{Eigen::Vector3f(10.0f, 0.45f, 3.1f), Eigen::Vector3f::UnitX()});
  EXPECT_NEAR(f.field.at(hour).sample(h).temperature_c, direct.temperature_c, 1e-4);
}

TEST(TemperatureField, OverpassSouthHalfShadedInTheMorningNorthHalfSunlit) {
  const Scene scene = Scene::load(test::shipped_scene("overpass"));
  const RayCaster caster(scene);
  const TemperatureField field(scene, caster);
  const std::size_t deck = *scene.surface_id("deck");
  const TemperatureField::Snapshot s = field.at(9.0);
  double south = 0.0, north = 0.0;
  int n = 0;
  for (float y = 1.0f; y < 13.5f; y += 0.5f, ++n) {
    south += s.sample(deck, Eigen::Vector3f(0.0f, -y, 5.6f), Eigen::Vector3f::UnitZ()).sun_fraction;
    north += s.sample(deck, Eigen::Vector3f(0.0f, y, 5.6f), Eigen::Vector3f::UnitZ()).sun_fraction;
  }
  EXPECT_NEAR(north / n, 1.0, 1e-9);
  EXPECT_LT(south / n, 0.3);
  // Underside at noon: in the deck's own shadow, so only the curve and the defects.
  const TemperatureField::Snapshot noon = field.at(12.75);
  const SurfaceSample under = noon.sample(deck, Eigen::Vector3f(0.0f, 12.0f, 5.0f), -Eigen::Vector3f::UnitZ());
  EXPECT_EQ(under.sun_fraction, 0.0f);
  EXPECT_NEAR(under.temperature_c, noon.material_temperature_c(scene.surface(deck).material_index), 1e-4);
}

}  // namespace
}  // namespace thermolio::sim
