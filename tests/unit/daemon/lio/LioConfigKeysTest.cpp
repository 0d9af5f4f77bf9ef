// The lio.* estimator keys: every LioConfig field has exactly one key, and setting a key changes that
// field and no other (a hand-written table of the fields, independent of the schema's bindings); the
// presets start the keys from lio_defaults_for(model) while keys a file sets win.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>

#include "daemon/DaemonConfig.hpp"
#include "tests/unit/support/KeyFieldTables.hpp"

namespace thermolio::daemon {
namespace {

using Field = std::function<double(const lio::LioConfig&)>;

const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> table{
      {"lio.scan.scan_period_s", [](const lio::LioConfig& c) { return double(c.scan.scan_period_s); }},
      {"lio.scan.min_range_m", [](const lio::LioConfig& c) { return double(c.scan.min_range_m); }},
      {"lio.scan.max_range_m", [](const lio::LioConfig& c) { return double(c.scan.max_range_m); }},
      {"lio.scan.first_return_only",
       [](const lio::LioConfig& c) { return double(c.scan.first_return_only); }},
      {"lio.scan.backward_jump_reset_s",
       [](const lio::LioConfig& c) { return double(c.scan.backward_jump_reset_s); }},
      {"lio.map.voxel_size_m", [](const lio::LioConfig& c) { return double(c.map.voxel_size_m); }},
      {"lio.map.max_points_per_voxel",
       [](const lio::LioConfig& c) { return double(c.map.max_points_per_voxel); }},
      {"lio.map.min_point_spacing_m",
       [](const lio::LioConfig& c) { return double(c.map.min_point_spacing_m); }},
      {"lio.map.window_radius_m", [](const lio::LioConfig& c) { return double(c.map.window_radius_m); }},
      {"lio.map.search_neighbourhood",
       [](const lio::LioConfig& c) { return double(c.map.search_neighbourhood); }},
      {"lio.map.recentre_min_travel_m",
       [](const lio::LioConfig& c) { return double(c.map.recentre_min_travel_m); }},
      {"lio.downsample_leaf_m", [](const lio::LioConfig& c) { return double(c.downsample_leaf_m); }},
      {"lio.map_insert_leaf_m", [](const lio::LioConfig& c) { return double(c.map_insert_leaf_m); }},
      {"lio.min_points_per_scan", [](const lio::LioConfig& c) { return double(c.min_points_per_scan); }},
      {"lio.gyro_noise_density_rad_s_sqrt_hz",
       [](const lio::LioConfig& c) { return double(c.gyro_noise_density_rad_s_sqrt_hz); }},
      {"lio.acc_noise_density_m_s2_sqrt_hz",
       [](const lio::LioConfig& c) { return double(c.acc_noise_density_m_s2_sqrt_hz); }},
      {"lio.gyro_bias_walk_rad_s2_sqrt_hz",
       [](const lio::LioConfig& c) { return double(c.gyro_bias_walk_rad_s2_sqrt_hz); }},
      {"lio.acc_bias_walk_m_s3_sqrt_hz",
       [](const lio::LioConfig& c) { return double(c.acc_bias_walk_m_s3_sqrt_hz); }},
      {"lio.imu_max_gap_s", [](const lio::LioConfig& c) { return double(c.imu_max_gap_s); }},
      {"lio.init_duration_s", [](const lio::LioConfig& c) { return double(c.init_duration_s); }},
      {"lio.init_max_gyro_std_rad_s",
       [](const lio::LioConfig& c) { return double(c.init_max_gyro_std_rad_s); }},
      {"lio.init_max_acc_std_m_s2", [](const lio::LioConfig& c) { return double(c.init_max_acc_std_m_s2); }},
      {"lio.init_max_gyro_change_rad_s",
       [](const lio::LioConfig& c) { return double(c.init_max_gyro_change_rad_s); }},
      {"lio.init_max_acc_change_m_s2",
       [](const lio::LioConfig& c) { return double(c.init_max_acc_change_m_s2); }},
      {"lio.init_gravity_min_m_s2", [](const lio::LioConfig& c) { return double(c.init_gravity_min_m_s2); }},
      {"lio.init_gravity_max_m_s2", [](const lio::LioConfig& c) { return double(c.init_gravity_max_m_s2); }},
      {"lio.init_rotation_sigma_rad",
       [](const lio::LioConfig& c) { return double(c.init_rotation_sigma_rad); }},
      {"lio.init_velocity_sigma_m_s",
       [](const lio::LioConfig& c) { return double(c.init_velocity_sigma_m_s); }},
      {"lio.init_gyro_bias_sigma_rad_s",
       [](const lio::LioConfig& c) { return double(c.init_gyro_bias_sigma_rad_s); }},
      {"lio.init_acc_bias_sigma_m_s2",
       [](const lio::LioConfig& c) { return double(c.init_acc_bias_sigma_m_s2); }},
      {"lio.init_gravity_sigma_m_s2",
       [](const lio::LioConfig& c) { return double(c.init_gravity_sigma_m_s2); }},
      {"lio.estimate_extrinsic", [](const lio::LioConfig& c) { return double(c.estimate_extrinsic); }},
      {"lio.extrinsic_rotation_sigma_rad",
       [](const lio::LioConfig& c) { return double(c.extrinsic_rotation_sigma_rad); }},
      {"lio.extrinsic_translation_sigma_m",
       [](const lio::LioConfig& c) { return double(c.extrinsic_translation_sigma_m); }},
      {"lio.plane_neighbours", [](const lio::LioConfig& c) { return double(c.plane_neighbours); }},
      {"lio.plane_max_neighbour_distance_m",
       [](const lio::LioConfig& c) { return double(c.plane_max_neighbour_distance_m); }},
      {"lio.plane_fit_max_distance_m",
       [](const lio::LioConfig& c) { return double(c.plane_fit_max_distance_m); }},
      {"lio.plane_min_score", [](const lio::LioConfig& c) { return double(c.plane_min_score); }},
      {"lio.point_to_plane_sigma_m",
       [](const lio::LioConfig& c) { return double(c.point_to_plane_sigma_m); }},
      {"lio.max_iterations", [](const lio::LioConfig& c) { return double(c.max_iterations); }},
      {"lio.convergence_rotation_rad",
       [](const lio::LioConfig& c) { return double(c.convergence_rotation_rad); }},
      {"lio.convergence_translation_m",
       [](const lio::LioConfig& c) { return double(c.convergence_translation_m); }},
      {"lio.reassociate_rotation_rad",
       [](const lio::LioConfig& c) { return double(c.reassociate_rotation_rad); }},
      {"lio.reassociate_translation_m",
       [](const lio::LioConfig& c) { return double(c.reassociate_translation_m); }},
      {"lio.degenerate_min_eigenvalue",
       [](const lio::LioConfig& c) { return double(c.degenerate_min_eigenvalue); }},
      {"lio.diverge_max_speed_m_s", [](const lio::LioConfig& c) { return double(c.diverge_max_speed_m_s); }},
      {"lio.diverge_max_gyro_bias_rad_s",
       [](const lio::LioConfig& c) { return double(c.diverge_max_gyro_bias_rad_s); }},
      {"lio.diverge_max_acc_bias_m_s2",
       [](const lio::LioConfig& c) { return double(c.diverge_max_acc_bias_m_s2); }},
      {"lio.diverge_min_residuals", [](const lio::LioConfig& c) { return double(c.diverge_min_residuals); }},
      {"lio.diverge_max_poor_scans",
       [](const lio::LioConfig& c) { return double(c.diverge_max_poor_scans); }},
      {"lio.stationary_window_s", [](const lio::LioConfig& c) { return double(c.stationary_window_s); }},
      {"lio.stationary_max_gyro_std_rad_s",
       [](const lio::LioConfig& c) { return double(c.stationary_max_gyro_std_rad_s); }},
      {"lio.stationary_max_acc_std_m_s2",
       [](const lio::LioConfig& c) { return double(c.stationary_max_acc_std_m_s2); }},
      {"lio.stationary_max_speed_m_s",
       [](const lio::LioConfig& c) { return double(c.stationary_max_speed_m_s); }},
      {"lio.stationary_max_rate_rad_s",
       [](const lio::LioConfig& c) { return double(c.stationary_max_rate_rad_s); }},
      {"lio.stationary_exit_factor",
       [](const lio::LioConfig& c) { return double(c.stationary_exit_factor); }},
      {"lio.max_queued_scans", [](const lio::LioConfig& c) { return double(c.max_queued_scans); }},
      {"lio.cv_velocity_walk_m_s2_sqrt_hz",
       [](const lio::LioConfig& c) { return double(c.cv_velocity_walk_m_s2_sqrt_hz); }},
      {"lio.cv_angular_rate_walk_rad_s2_sqrt_hz",
       [](const lio::LioConfig& c) { return double(c.cv_angular_rate_walk_rad_s2_sqrt_hz); }},
      {"lio.cv_init_velocity_sigma_m_s", [](const lio::LioConfig& c) { return double(c.cv_init_velocity_sigma_m_s); }},
      {"lio.cv_init_angular_rate_sigma_rad_s",
       [](const lio::LioConfig& c) { return double(c.cv_init_angular_rate_sigma_rad_s); }},
      {"lio.cv_deskew_passes", [](const lio::LioConfig& c) { return double(c.cv_deskew_passes); }},
      {"lio.cv_step_s", [](const lio::LioConfig& c) { return double(c.cv_step_s); }},
      {"lio.motion_model", [](const lio::LioConfig& c) { return double(int(c.motion_model)); }},
      {"lio.no_imu_after_s", [](const lio::LioConfig& c) { return double(c.no_imu_after_s); }},
  };
  return table;
}

TEST(LioConfigKeys, EveryFieldHasOneDocumentedKey) {
  // Against LioConfig's own declarations: a key added there fails here until the table reads its field.
  DaemonConfig c;
  test::expect_table_reads_every_declared_key<lio::LioConfig>(fields(), "lio", c.schema());
}

TEST(LioConfigKeys, EachKeySetsItsFieldAndNoOther) {
  const lio::LioConfig defaults = lio::lio_defaults_for("avia");
  for (const auto& [key, field] : fields()) {
    DaemonConfig c;
    config::ConfigSchema schema = c.schema();
    const double before = field(defaults);
    std::string text;
    if (key == "lio.map.search_neighbourhood") {
      text = "19";
    } else if (key == "lio.motion_model") {
      text = "constant_velocity";
    } else if (key == "lio.scan.first_return_only" || key == "lio.estimate_extrinsic") {
      text = before != 0 ? "false" : "true";
    } else {
      // Inside every range: a little smaller for fractions and bounded keys, larger otherwise.
      const double v = before == 0 ? 0.5 : before < 1 ? before * 0.75 : before + 1;
      text = std::to_string(v);
      bool integer = false;
      for (const char* k :
           {"max_points_per_voxel", "min_points_per_scan", "plane_neighbours", "max_iterations",
            "diverge_min_residuals", "diverge_max_poor_scans", "max_queued_scans", "cv_deskew_passes"}) {
        integer |= key.find(k) != std::string::npos;
      }
      if (integer) text = std::to_string(static_cast<long long>(v == before ? v + 1 : v));
    }
    ASSERT_NO_THROW(schema.set(key, text, true)) << key << " = " << text;
    test::expect_only_its_field_changed(fields(), key, text, c.lio.estimator(), defaults);
  }
}

TEST(LioConfigKeys, PresetStartsFromTheModelsDefaultsAndTheFileWins) {
  const lio::LioConfig mid70 = lio::lio_defaults_for("mid70"), avia = lio::lio_defaults_for("avia");
  ASSERT_NE(mid70.downsample_leaf_m, avia.downsample_leaf_m);  // else this test shows nothing
  DaemonConfig c;
  config::ConfigSchema schema = c.schema();
  const std::string yaml = "lio:\n  preset: mid70\n  max_iterations: 7\n";
  load_with_lio_preset(
      c, [&] { schema.load_yaml(yaml, "test.yaml"); }, "test.yaml");
  EXPECT_EQ(c.lio.defaults_model, "mid70");
  EXPECT_EQ(c.lio.estimator().downsample_leaf_m, mid70.downsample_leaf_m);
  EXPECT_EQ(c.lio.estimator().max_iterations, 7);
  // A file value wins over the preset too.
  DaemonConfig d;
  config::ConfigSchema ds = d.schema();
  load_with_lio_preset(d, [&] { ds.load_yaml("lio:\n  preset: mid70\n  downsample_leaf_m: 0.25\n", "t"); }, "t");
  EXPECT_EQ(d.lio.estimator().downsample_leaf_m, 0.25);
  // auto without a replay or a rig file: the LiDAR-only rig's model (an Avia).
  DaemonConfig e;
  config::ConfigSchema es = e.schema();
  load_with_lio_preset(e, [&] { es.load_yaml("", "t"); }, "t");
  EXPECT_EQ(e.lio.defaults_model, rig::lidar_only_rig().lidar.model);
}

TEST(LioConfigKeys, RulesAcrossKeysAreRefusedByName) {
  DaemonConfig c;
  config::ConfigSchema schema = c.schema();
  schema.set("lio.scan.min_range_m", "50", true);
  schema.set("lio.scan.max_range_m", "10", true);
  try {
    c.validate("test.yaml");
    FAIL() << "max_range_m below min_range_m accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lio.scan.max_range_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace thermolio::daemon
