// bench_lio_replay: a simulator (or rig) MCAP recording's raw/lidar + raw/imu through the LIO Estimator as
// fast as possible, on one thread: the body-frame trajectory of scan-end states (TUM, seconds), per-scan
// processing time (median / p99 / max), iterations, residuals, statuses and peak RSS; with the
// simulator's ground truth (FILE.truth/trajectory.tum) a quick ATE after SE(3) alignment (Umeyama) and the
// end drift. The official evaluation is thermolio-analyze; this is the estimator's development loop.
//
//   bench_lio_replay FILE.mcap [--truth DIR] [--rig rig.yaml] [--out EST.tum] [--model avia|mid70]
//                    [--leaf M] [--iterations N] [--extrinsic] [--quiet]
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/lio/Estimator.hpp"
#include "common/lio/LioConfig.hpp"
#include "common/livox/scan/ImuConversion.hpp"
#include "common/livox/scan/ScanAssembler.hpp"
#include "common/livox/DataPacket.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/rig/RigCalibration.hpp"

using namespace thermolio;

namespace {

struct TumPose {
  double t = 0;
  int64_t stamp_ns = 0;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

std::vector<TumPose> read_tum(const std::string& path) {
  std::vector<TumPose> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    TumPose p;
    double x, y, z, qx, qy, qz, qw;
    if (s >> p.t >> x >> y >> z >> qx >> qy >> qz >> qw) {
      p.p = {x, y, z};
      p.q = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
      out.push_back(p);
    }
  }
  return out;
}

// Truth at t by linear / slerp interpolation; false outside.
bool truth_at(const std::vector<TumPose>& truth, double t, TumPose& out) {
  const auto it = std::lower_bound(truth.begin(), truth.end(), t, [](const TumPose& p, double v) { return p.t < v; });
  if (it == truth.end() || it == truth.begin()) {
    if (it != truth.end() && std::abs(it->t - t) < 1e-6) {
      out = *it;
      return true;
    }
    return false;
  }
  const TumPose& b = *it;
  const TumPose& a = *(it - 1);
  const double f = (t - a.t) / (b.t - a.t);
  out.t = t;
  out.p = (1 - f) * a.p + f * b.p;
  out.q = a.q.slerp(f, b.q);
  return true;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, std::size_t(std::ceil(q * double(v.size()))) - (q > 0 ? 1 : 0));
  return v[i];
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
  app.add_option("--errors", errors_path, "per-pose errors after alignment: t, position error m, rotation error deg, err xyz");
  std::vector<std::string> sets;
  app.add_option("--set", sets, "KEY=VALUE overrides of numeric LioConfig keys (see the list in the source)");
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
  const std::map<std::string, double*> keys = {
      {"downsample_leaf_m", &config.downsample_leaf_m},
      {"map_insert_leaf_m", &config.map_insert_leaf_m},
      {"gyro_noise_density_rad_s_sqrt_hz", &config.gyro_noise_density_rad_s_sqrt_hz},
      {"acc_noise_density_m_s2_sqrt_hz", &config.acc_noise_density_m_s2_sqrt_hz},
      {"gyro_bias_walk_rad_s2_sqrt_hz", &config.gyro_bias_walk_rad_s2_sqrt_hz},
      {"acc_bias_walk_m_s3_sqrt_hz", &config.acc_bias_walk_m_s3_sqrt_hz},
      {"point_to_plane_sigma_m", &config.point_to_plane_sigma_m},
      {"plane_fit_max_distance_m", &config.plane_fit_max_distance_m},
      {"plane_max_neighbour_distance_m", &config.plane_max_neighbour_distance_m},
      {"plane_min_score", &config.plane_min_score},
      {"degenerate_min_eigenvalue", &config.degenerate_min_eigenvalue},
      {"reassociate_translation_m", &config.reassociate_translation_m},
      {"reassociate_rotation_rad", &config.reassociate_rotation_rad},
      {"map.voxel_size_m", &config.map.voxel_size_m},
      {"map.min_point_spacing_m", &config.map.min_point_spacing_m},
      {"init_acc_bias_sigma_m_s2", &config.init_acc_bias_sigma_m_s2},
      {"init_gravity_sigma_m_s2", &config.init_gravity_sigma_m_s2},
      {"init_gyro_bias_sigma_rad_s", &config.init_gyro_bias_sigma_rad_s},
  };
  for (const std::string& kv : sets) {
    const auto eq = kv.find('=');
    const auto k = keys.find(kv.substr(0, eq));
    if (eq == std::string::npos || k == keys.end()) {
      std::fprintf(stderr, "--set %s: unknown key\n", kv.c_str());
      return 2;
    }
    *k->second = std::stod(kv.substr(eq + 1));
  }

  const mcap::McapReader reader(path);
  std::map<uint16_t, int> kinds;  // 0 lidar, 1 imu
  for (const auto& [id, channel] : reader.channels()) {
    if (channel.topic == dds::topic_spec(dds::TopicId::RawLidar).name) kinds[id] = 0;
    if (channel.topic == dds::topic_spec(dds::TopicId::RawImu).name) kinds[id] = 1;
  }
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
      if (!quiet && (results.size() % 50 == 0 || r.state.status != lio::LioStatus::Tracking || getenv("LIO_ALL"))) {
        std::printf("scan %4zu  %-12s it %d  res %5d/%5d  %.2f ms  eig %.4f  bg %+.4f %+.4f %+.4f  ba %+.3f %+.3f %+.3f  %s\n",
                    results.size(), lio::to_string(r.state.status), r.iterations, r.residuals, r.downsampled_points,
                    r.processing_ms, r.normalised_min_eigenvalue, r.state.gyro_bias_rad_s.x(), r.state.gyro_bias_rad_s.y(),
                    r.state.gyro_bias_rad_s.z(), r.state.acc_bias_m_s2.x(), r.state.acc_bias_m_s2.y(),
                    r.state.acc_bias_m_s2.z(), r.state.detail.c_str());
      }
      results.push_back(std::move(r));
    }
  };
  auto cursor = reader.messages();
  uint64_t imu_count = 0, packet_count = 0;
  while (const mcap::MessageView* m = cursor.next()) {
    const auto it = kinds.find(m->channel_id);
    if (it == kinds.end()) continue;
    const std::span<const uint8_t> cdr(reinterpret_cast<const uint8_t*>(m->data.data()), m->data.size());
    if (it->second == 1) {
      const auto s = dds::decode_cdr<thermolio_msg_RawImu>(cdr, path);
      const livox::ImuSample raw{float(s->angular_velocity_rad_s.x), float(s->angular_velocity_rad_s.y),
                                 float(s->angular_velocity_rad_s.z), float(s->linear_acceleration_g.x),
                                 float(s->linear_acceleration_g.y), float(s->linear_acceleration_g.z)};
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
  std::vector<TumPose> est;
  for (const lio::ScanResult& r : results) {
    ++statuses[lio::to_string(r.state.status)];
    if (r.state.status == lio::LioStatus::Diverged) ++diverged;
    if (r.state.status != lio::LioStatus::Tracking && r.state.status != lio::LioStatus::Degenerate) continue;
    ms.push_back(r.processing_ms);
    iter_sum += r.iterations;
    res_sum += r.residuals;
    ++tracked;
    est.push_back({double(r.state.stamp_ns) * 1e-9, r.state.stamp_ns, r.state.p_world_body_m, r.state.R_world_body});
  }
  if (!out_path.empty()) {
    std::ofstream out(out_path);
    out << "# bench_lio_replay: body (IMU) frame in the LIO world frame, scan-end states\n";
    out << "# timestamp tx ty tz qx qy qz qw\n";
    char line[256];
    for (const TumPose& p : est) {
      std::snprintf(line, sizeof line, "%lld.%09lld %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n",
                    (long long)(p.stamp_ns / 1000000000), (long long)(p.stamp_ns % 1000000000), p.p.x(), p.p.y(), p.p.z(),
                    p.q.x(), p.q.y(), p.q.z(), p.q.w());
      out << line;
    }
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const lio::EstimatorStats st = estimator.stats();
  std::printf("\n%s (%s): %llu packets, %llu IMU, %zu scans; statuses:", path.c_str(), model.c_str(),
              (unsigned long long)packet_count, (unsigned long long)imu_count, results.size());
  for (const auto& [name, n] : statuses) std::printf(" %s %d", name.c_str(), n);
  std::printf("\nper scan: median %.2f ms  p99 %.2f ms  max %.2f ms  mean iterations %.2f  mean residuals %.0f\n",
              percentile(ms, 0.5), percentile(ms, 0.99), ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end()),
              tracked ? iter_sum / tracked : 0.0, tracked ? res_sum / tracked : 0.0);
  std::printf("map %zu points in %zu voxels; resets %llu; imu dropped %llu; peak RSS %.1f MB\n", st.map_points,
              st.map_voxels, (unsigned long long)st.resets, (unsigned long long)st.imu_dropped,
              double(usage.ru_maxrss) / 1024.0);

  if (!truth_dir.empty() && est.size() >= 3) {
    const std::vector<TumPose> truth = read_tum(truth_dir + "/trajectory.tum");
    std::vector<TumPose> e, g;
    for (const TumPose& p : est) {
      TumPose t;
      if (truth_at(truth, p.t, t)) {
        e.push_back(p);
        g.push_back(t);
      }
    }
    Eigen::Matrix3Xd E(3, e.size()), G(3, e.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
      E.col(long(i)) = e[i].p;
      G.col(long(i)) = g[i].p;
    }
    const Eigen::Matrix4d T = Eigen::umeyama(E, G, false);
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = T.topRightCorner<3, 1>();
    double sq = 0, max_err = 0, path_m = 0, rot_sq = 0;
    std::ofstream errors;
    if (!errors_path.empty()) errors.open(errors_path);
    for (std::size_t i = 0; i < e.size(); ++i) {
      const double err = (R * e[i].p + t - g[i].p).norm();
      sq += err * err;
      max_err = std::max(max_err, err);
      if (i > 0) path_m += (g[i].p - g[i - 1].p).norm();
      // Rotation error with the estimate aligned at the first pose (a position-only fit leaves the
      // rotation about a straight path free).
      const Eigen::Quaterniond qa(g[0].q * e[0].q.inverse() * e[i].q);
      const double ang = qa.angularDistance(g[i].q);
      rot_sq += ang * ang;
      if (errors.is_open()) {
        const Eigen::Vector3d d = R * e[i].p + t - g[i].p;
        const Eigen::Vector3d rv = Eigen::AngleAxisd(g[i].q.inverse() * qa).angle() *
                                   Eigen::AngleAxisd(g[i].q.inverse() * qa).axis();
        errors << e[i].t - e[0].t << " " << err << " " << ang * 180 / M_PI << " " << d.transpose() << " "
               << rv.transpose() * 180 / M_PI << "\n";
      }
    }
    const double end_err = (R * e.back().p + t - g.back().p).norm();
    // Drift from the start: the estimate put into the truth's world through the first matched pose only.
    const Eigen::Isometry3d T0 = Eigen::Translation3d(g[0].p) * g[0].q * (Eigen::Translation3d(e[0].p) * e[0].q).inverse();
    const double end_err_start = (T0 * e.back().p - g.back().p).norm();
    std::printf("ATE RMSE %.4f m (max %.4f m), rotation RMSE %.3f deg over %zu poses; path %.2f m;\n"
                "end error %.4f m (%.3f %% of path) after SE(3) alignment, %.4f m (%.3f %%) aligned at the start\n",
                std::sqrt(sq / double(e.size())), max_err, std::sqrt(rot_sq / double(e.size())) * 180 / M_PI, e.size(),
                path_m, end_err, 100 * end_err / std::max(path_m, 1e-9), end_err_start,
                100 * end_err_start / std::max(path_m, 1e-9));
  }
  std::printf("diverged scans: %d\n", diverged);
  return 0;
}
