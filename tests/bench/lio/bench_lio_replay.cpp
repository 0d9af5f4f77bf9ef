// bench_lio_replay: a simulator (or rig) MCAP recording's raw/lidar + raw/imu through the LIO Estimator as
// fast as possible, on one thread: the body-frame trajectory of scan-end states (TUM, seconds), per-scan
// processing time (median / p99 / max), iterations, residuals, statuses and peak RSS; with the
// simulator's ground truth (FILE.truth/trajectory.tum) the ATE and end drift of thermolio-analyze's
// trajectory evaluation (the same code, so the figures compare with the daemon's). This is the estimator's
// development loop: the raw topics are read as the daemon's --replay reads them (common/recording), --set
// takes the daemon's lio.* keys (its config schema, ranges checked), the trajectory is written as the daemon
// writes it (common/util/TumFormat).
//
//   bench_lio_replay FILE.mcap [--truth DIR] [--rig rig.yaml] [--out EST.tum] [--model avia|mid70]
//                    [--leaf M] [--iterations N] [--extrinsic] [--quiet] [--set lio.KEY=VALUE ...]
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "clients/analyze/trajectory/Evaluation.hpp"
#include "clients/analyze/trajectory/TumTrajectory.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/lio/Estimator.hpp"
#include "common/lio/LioConfig.hpp"
#include "common/livox/DataPacket.hpp"
#include "common/livox/scan/ImuConversion.hpp"
#include "common/livox/scan/ScanAssembler.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/recording/RawTopics.hpp"
#include "common/rig/RigCalibration.hpp"
#include "common/util/TumFormat.hpp"

using namespace thermolio;

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i =
      std::min(v.size() - 1, std::size_t(std::ceil(q * double(v.size()))) - (q > 0 ? 1 : 0));
  return v[i];
}

// --set KEY=VALUE through the keys LioConfig declares, under lio. as in the daemon's configuration ("lio."
// may be left out): the same keys, types and ranges. Throws config::ConfigError naming the key.
void apply_sets(const std::vector<std::string>& sets, lio::LioConfig& config) {
  config::ConfigSchema schema;
  schema.add_group("lio", &config);
  for (const std::string& kv : sets) schema.set_assignment(kv, "--set", "lio");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("LIO estimator replay benchmark");
  std::string path, truth_dir, rig_path, out_path, model, errors_path;
  double leaf_m = -1, imu_offset_ms = 0;
  int iterations = 0;
  bool extrinsic = false, quiet = false;
  app.add_option("file", path, "MCAP recording with raw/lidar and raw/imu")->required();
  app.add_option("--truth", truth_dir, "Ground-truth folder (default FILE.truth if present)");
  app.add_option("--rig", rig_path, "Rig file for T_imu_lidar (default TRUTH/rig.yaml)");
  app.add_option("--out", out_path, "Estimated trajectory (TUM)");
  app.add_option("--model", model, "LioConfig defaults: avia, mid70 (default: the recording's sensor_model)");
  app.add_option("--leaf", leaf_m, "downsample_leaf_m override");
  app.add_option("--iterations", iterations, "max_iterations override");
  app.add_option("--imu-offset-ms", imu_offset_ms, "added to every IMU stamp (timing sensitivity)");
  app.add_flag("--extrinsic", extrinsic, "estimate the extrinsic online");
  app.add_flag("--quiet", quiet, "no per-second progress lines");
  app.add_option(
      "--errors", errors_path,
      "per-pose errors after the ATE alignment: t, position error m, rotation error deg, err xyz m, "
      "rotation error vector deg");
  std::vector<std::string> sets;
  app.add_option("--set", sets, "lio.KEY=VALUE overrides, any key of the daemon's lio.* configuration");
  CLI11_PARSE(app, argc, argv);
  if (truth_dir.empty() && std::ifstream(path + ".truth/trajectory.tum")) truth_dir = path + ".truth";
  if (rig_path.empty() && !truth_dir.empty()) rig_path = truth_dir + "/rig.yaml";

  Eigen::Isometry3d T_imu_lidar = Eigen::Isometry3d::Identity();
  if (!rig_path.empty()) {
    const rig::RigCalibration rig = rig::RigCalibration::load_file(rig_path);
    T_imu_lidar = rig.T_imu_lidar;
    if (model.empty()) model = rig.lidar.model;
  }
  if (model.empty()) model = "avia";
  lio::LioConfig config = lio::lio_defaults_for(model);
  if (leaf_m >= 0) config.downsample_leaf_m = leaf_m;
  if (iterations > 0) config.max_iterations = iterations;
  config.estimate_extrinsic = extrinsic;
  try {
    apply_sets(sets, config);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "--set: %s\n", e.what());
    return 2;
  }

  const mcap::McapReader reader(path);
  const std::set<std::uint16_t> lidar_channels =
      recording::topic_channels(reader, dds::TopicId::RawLidar, "");
  const std::set<std::uint16_t> imu_channels = recording::topic_channels(reader, dds::TopicId::RawImu, "");
  lio::Estimator estimator(config, T_imu_lidar);
  livox::ScanAssembler assembler(config.scan);
  livox::DataPacket parsed;
  std::vector<lio::Scan> done;
  std::vector<lio::ScanResult> results;
  const auto collect = [&] {
    for (lio::ScanResult& r : estimator.process()) {
      r.world_points_m.clear();
      r.world_points_m.shrink_to_fit();
      r.intensity.clear();
      r.intensity.shrink_to_fit();
      r.point_time_s.clear();
      r.point_time_s.shrink_to_fit();
      if (!quiet &&
          (results.size() % 50 == 0 || r.state.status != lio::LioStatus::Tracking || getenv("LIO_ALL"))) {
        std::printf(
            "scan %4zu  %-12s it %d  res %5d/%5d  %.2f ms  eig %.4f  bg %+.4f %+.4f %+.4f  ba %+.3f %+.3f "
            "%+.3f  %s\n",
            results.size(), lio::to_string(r.state.status), r.iterations, r.residuals, r.downsampled_points,
            r.processing_ms, r.normalised_min_eigenvalue, r.state.gyro_bias_rad_s.x(),
            r.state.gyro_bias_rad_s.y(), r.state.gyro_bias_rad_s.z(), r.state.acc_bias_m_s2.x(),
            r.state.acc_bias_m_s2.y(), r.state.acc_bias_m_s2.z(), r.state.detail.c_str());
      }
      results.push_back(std::move(r));
    }
  };
  auto cursor = reader.messages();
  uint64_t imu_count = 0, packet_count = 0;
  while (const mcap::MessageView* m = cursor.next()) {
    const bool is_imu = imu_channels.count(m->channel_id) > 0;
    if (!is_imu && lidar_channels.count(m->channel_id) == 0) continue;
    const std::span<const uint8_t> cdr = recording::message_bytes(*m);
    if (is_imu) {
      const auto s = dds::decode_cdr<thermolio_msg_RawImu>(cdr, path);
      const livox::ImuSample raw{float(s->angular_velocity_rad_s.x), float(s->angular_velocity_rad_s.y),
                                 float(s->angular_velocity_rad_s.z), float(s->linear_acceleration_g.x),
                                 float(s->linear_acceleration_g.y),  float(s->linear_acceleration_g.z)};
      estimator.add_imu(livox::imu_from_livox(s->stamp_ns + int64_t(imu_offset_ms * 1e6), raw));
      ++imu_count;
      continue;
    }
    const auto s = dds::decode_cdr<thermolio_msg_RawLidarPacket>(cdr, path);
    const auto bytes = dds::elements(s->packet);
    livox::parse_data_packet({reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()},
                             livox::point_interval_ns_of_model(dds::view(s->sensor_model)), parsed);
    if (parsed.imu) {
      estimator.add_imu(livox::imu_from_livox(s->stamp_ns, *parsed.imu));
      ++imu_count;
      continue;
    }
    ++packet_count;
    done.clear();
    assembler.add_packet(s->stamp_ns, parsed, done);
    for (lio::Scan& scan : done) estimator.add_scan(std::move(scan));
    if (!done.empty()) collect();
  }
  while (auto scan = assembler.flush()) estimator.add_scan(std::move(*scan));
  collect();

  // Trajectory and figures.
  std::vector<double> ms;
  std::map<std::string, int> statuses;
  double iter_sum = 0, res_sum = 0;
  int tracked = 0, diverged = 0;
  analyze::Trajectory est;
  for (const lio::ScanResult& r : results) {
    ++statuses[lio::to_string(r.state.status)];
    if (r.state.status == lio::LioStatus::Diverged) ++diverged;
    if (r.state.status != lio::LioStatus::Tracking && r.state.status != lio::LioStatus::Degenerate) continue;
    ms.push_back(r.processing_ms);
    iter_sum += r.iterations;
    res_sum += r.residuals;
    ++tracked;
    est.push_back({r.state.stamp_ns, r.state.p_world_body_m, r.state.R_world_body});
  }
  if (!out_path.empty()) {
    std::ofstream out(out_path);
    out << "# bench_lio_replay: body (IMU) frame in the LIO world frame, scan-end states\n";
    out << "# timestamp tx ty tz qx qy qz qw\n";
    for (const analyze::StampedPose& p : est) {
      const Eigen::Vector3d& t = p.position_m;
      const Eigen::Quaterniond& q = p.orientation;
      out << util::format_tum_line(p.stamp_ns, t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()) << '\n';
    }
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const lio::EstimatorStats st = estimator.stats();
  std::printf("\n%s (%s): %llu packets, %llu IMU, %zu scans; statuses:", path.c_str(), model.c_str(),
              (unsigned long long)packet_count, (unsigned long long)imu_count, results.size());
  for (const auto& [name, n] : statuses) std::printf(" %s %d", name.c_str(), n);
  std::printf(
      "\nper scan: median %.2f ms  p99 %.2f ms  max %.2f ms  mean iterations %.2f  mean residuals %.0f\n",
      percentile(ms, 0.5), percentile(ms, 0.99), ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end()),
      tracked ? iter_sum / tracked : 0.0, tracked ? res_sum / tracked : 0.0);
  std::printf("map %zu points in %zu voxels; resets %llu; imu dropped %llu; peak RSS %.1f MB\n",
              st.map_points, st.map_voxels, (unsigned long long)st.resets, (unsigned long long)st.imu_dropped,
              double(usage.ru_maxrss) / 1024.0);

  if (!truth_dir.empty() && est.size() >= 3) {
    const std::string truth_path = truth_dir + "/trajectory.tum";
    const analyze::Trajectory truth = analyze::read_tum_trajectory(truth_path);
    const analyze::TrajectoryEvaluation ev = analyze::evaluate_trajectory(
        est, truth, analyze::EvaluationConfig{}, "bench_lio_replay estimate", truth_path);
    const analyze::AbsoluteError& ate = ev.ate;
    if (!errors_path.empty()) {
      std::ofstream errors(errors_path);
      const Eigen::Isometry3d& T = ate.alignment.T_truth_estimate;
      const auto& poses = ev.association.poses;
      for (std::size_t i = 0; i < poses.size(); ++i) {
        const Eigen::Vector3d d =
            T * poses[i].T_world_estimate.translation() - poses[i].T_world_truth.translation();
        const Eigen::AngleAxisd r(Eigen::Matrix3d(poses[i].T_world_truth.linear().transpose() * T.linear() *
                                                  poses[i].T_world_estimate.linear()));
        errors << double(poses[i].stamp_ns - poses[0].stamp_ns) * 1e-9 << " " << d.norm() << " "
               << r.angle() * 180 / M_PI << " " << d.transpose() << " "
               << (r.angle() * r.axis()).transpose() * 180 / M_PI << "\n";
      }
    }
    std::printf(
        "ATE RMSE %.4f m (max %.4f m, %s alignment), rotation RMSE %.3f deg over %zu poses; path %.2f m;\n"
        "end error %.4f m after the ATE alignment; end drift %.4f m (%.3f %% of path) aligned on the first "
        "%.1f s\n",
        ate.position_m.rmse, ate.position_m.max, analyze::to_string(ate.alignment.method),
        ate.rotation_deg.rmse, ate.position_m.count, ev.path_length_m,
        ate.position_error_m.empty() ? 0.0 : ate.position_error_m.back(), ev.end_drift.drift_m,
        ev.end_drift.drift_pct, ev.end_drift.alignment_span_s);
  }
  std::printf("diverged scans: %d\n", diverged);
  return 0;
}
