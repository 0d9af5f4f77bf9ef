// The fusion.* keys: every FusionConfig field has exactly one key, and setting a key changes that field and
// no other (a hand-written table of the fields, independent of the schema's bindings); the rules across
// fields are refused naming the key; the daemon-side keys (fusion.enabled, map.tile_rate_hz, fusion.map_file)
// reach their settings.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>

#include "daemon/DaemonConfig.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "daemon/lio/LioPublisher.hpp"
#include "sim/rig/DefaultRig.hpp"
#include "tests/unit/support/KeyFieldTables.hpp"

namespace thermolio::daemon {
namespace {

using Field = std::function<double(const fusion::FusionConfig&)>;

const std::map<std::string, Field>& fields() {
  using C = fusion::FusionConfig;
  static const std::map<std::string, Field> table{
      {"fusion.window_s", [](const C& c) { return c.window_s; }},
      {"fusion.zbuffer_cell_px", [](const C& c) { return double(c.zbuffer_cell_px); }},
      {"fusion.zbuffer_dilate_cells", [](const C& c) { return double(c.zbuffer_dilate_cells); }},
      {"fusion.occlusion_tolerance_m", [](const C& c) { return c.occlusion_tolerance_m; }},
      {"fusion.occlusion_tolerance_relative", [](const C& c) { return c.occlusion_tolerance_relative; }},
      {"fusion.emissivity", [](const C& c) { return c.emissivity; }},
      {"fusion.reflected_temperature_c", [](const C& c) { return c.reflected_temperature_c; }},
      {"fusion.edge_guard_px", [](const C& c) { return double(c.edge_guard_px); }},
      {"fusion.edge_guard_step_k", [](const C& c) { return c.edge_guard_step_k; }},
      {"fusion.reflect_sky_on_upward_surfaces",
       [](const C& c) { return double(c.reflect_sky_on_upward_surfaces); }},
      {"fusion.sky_temperature_c", [](const C& c) { return c.sky_temperature_c; }},
      {"fusion.min_range_m", [](const C& c) { return c.min_range_m; }},
      {"fusion.max_range_m", [](const C& c) { return c.max_range_m; }},
      {"fusion.max_incidence_deg", [](const C& c) { return c.max_incidence_deg; }},
      {"fusion.border_margin_px", [](const C& c) { return c.border_margin_px; }},
      {"fusion.blur_rate_scale_rad_s", [](const C& c) { return c.blur_rate_scale_rad_s; }},
      {"fusion.normal_voxel_m", [](const C& c) { return c.normal_voxel_m; }},
      {"fusion.voxel_size_m", [](const C& c) { return c.voxel_size_m; }},
      {"fusion.stationary_voxel_size_m", [](const C& c) { return c.stationary_voxel_size_m; }},
      {"fusion.tile_size_m", [](const C& c) { return c.tile_size_m; }},
      {"fusion.max_voxels", [](const C& c) { return double(c.max_voxels); }},
  };
  return table;
}

TEST(FusionConfigKeys, EveryFieldHasOneDocumentedKey) {
  // Against FusionConfig's own declarations: a key added there fails here until the table reads its field.
  DaemonConfig c;
  test::expect_table_reads_every_declared_key<fusion::FusionConfig>(fields(), "fusion", c.schema());
  // The defaults are FusionConfig's.
  EXPECT_EQ(c.fusion.config().window_s, fusion::FusionConfig{}.window_s);
  EXPECT_EQ(c.fusion.config().max_voxels, fusion::FusionConfig{}.max_voxels);
  EXPECT_EQ(c.fusion.config().zbuffer_cell_px, fusion::FusionConfig{}.zbuffer_cell_px);
}

TEST(FusionConfigKeys, EachKeySetsItsFieldAndNoOther) {
  const fusion::FusionConfig defaults;
  for (const auto& [key, field] : fields()) {
    DaemonConfig c;
    config::ConfigSchema schema = c.schema();
    const double before = field(defaults);
    // Inside every range: a little smaller for fractions and bounded keys, larger otherwise.
    const double v = before == 0                                        ? 0.5
                     : before <= 1 || key == "fusion.max_incidence_deg" ? before * 0.75
                                                                        : before + 1;
    std::string text = std::to_string(v);
    if (key == "fusion.zbuffer_cell_px" || key == "fusion.zbuffer_dilate_cells" ||
        key == "fusion.edge_guard_px" || key == "fusion.max_voxels") {
      text = std::to_string(static_cast<long long>(before) + 1);
    }
    if (key == "fusion.reflect_sky_on_upward_surfaces") text = "true";
    ASSERT_NO_THROW(schema.set(key, text, true)) << key << " = " << text;
    test::expect_only_its_field_changed(fields(), key, text, c.fusion.config(), defaults);
  }
}

TEST(FusionConfigKeys, RulesAcrossFieldsAreRefusedByKey) {
  DaemonConfig c;
  config::ConfigSchema schema = c.schema();
  schema.set("fusion.voxel_size_m", "0.01", true);
  schema.set("fusion.stationary_voxel_size_m", "0.02", true);
  try {
    c.validate("test.yaml");
    FAIL() << "a stationary voxel larger than the voxel accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.key(), "fusion.stationary_voxel_size_m") << e.what();
  }
  // A map file of an unknown format: the key's own rule refuses it as it is set.
  DaemonConfig d;
  config::ConfigSchema ds = d.schema();
  try {
    ds.set("fusion.map_file", "map.obj", true);
    FAIL() << "a map file of an unknown format accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.key(), "fusion.map_file") << e.what();
  }
  EXPECT_EQ(d.fusion.map_file, "");
}

TEST(FusionConfigKeys, DaemonKeysReachTheStageAndThePublishers) {
  DaemonConfig c;
  config::ConfigSchema schema = c.schema();
  schema.load_yaml(
      "fusion:\n  enabled: true\n  window_s: 0.08\n  map_file: out/m.ply\n  frame_queue_capacity: 40\nmap:\n"
      "  tile_rate_hz: 2.5\n",
      "t");
  c.validate("t");
  EXPECT_TRUE(c.fusion_active());
  EXPECT_EQ(c.fusion.map.tile_rate_hz, 2.5);
  EXPECT_EQ(c.fusion.map_file, "out/m.ply");
  // The fusion publishes the cloud; the LIO publisher keeps the pose only.
  EXPECT_FALSE(c.lio_publisher_config().publish_cloud);
  const rig::RigCalibration rig = sim::default_rig();
  const FusionStageConfig sc = c.fusion_stage_config(rig, "s1");
  EXPECT_EQ(sc.pipeline.fusion.window_s, 0.08);
  EXPECT_EQ(sc.pipeline.session_id, "s1");
  EXPECT_EQ(sc.pipeline.intrinsics, rig.camera.intrinsics);
  // The key bounds the queue and the frames the pipeline holds for their scans alike (its help says so).
  EXPECT_EQ(sc.frame_queue_capacity, 40u);
  EXPECT_EQ(sc.pipeline.max_held_frames, 40u);
  // T_cam_body maps a body (IMU) point to the camera as T_cam_lidar after T_lidar_imu.
  const Eigen::Vector3d p_body(1.0, -2.0, 0.5);
  const Eigen::Vector3d via_lidar = rig.T_cam_lidar * (rig.T_imu_lidar.inverse() * p_body);
  EXPECT_LT((sc.pipeline.T_cam_body * p_body - via_lidar).norm(), 1e-12);
  // Off: the LIO publisher sends the cloud again; off with the LIO too.
  schema.set("fusion.enabled", "false", true);
  EXPECT_FALSE(c.fusion_active());
  EXPECT_TRUE(c.lio_publisher_config().publish_cloud);
  schema.set("fusion.enabled", "true", true);
  schema.set("lio.enabled", "false", true);
  EXPECT_FALSE(c.fusion_active());
}

}  // namespace
}  // namespace thermolio::daemon
