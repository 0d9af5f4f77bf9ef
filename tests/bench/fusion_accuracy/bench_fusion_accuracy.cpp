// bench_fusion_accuracy: how true the thermal map is (issue 5, section 5), against the simulator's truth.
//
//   bench_fusion_accuracy evaluate --map MAP.ply --trajectory EST.tum --truth FILE.truth [--json OUT.json]
//   bench_fusion_accuracy perturb-rig --in rig.yaml --out rig-perturbed.yaml [--rotation-deg 1] [--translation-m 0.02]
//   bench_fusion_accuracy synthetic --truth FILE.truth --map MAP.ply --trajectory EST.tum [--leak-occluded]
//   bench_fusion_accuracy topic-rate REC.mcap... [--topics thermolio/cloud thermolio/map_tile] [--json OUT]
//
// topic-rate: what a subscriber received: per topic the messages, their serialised (CDR) bytes and the
// rate over the recording's receive-time span, in bytes/s and Mbit/s (payload only; DDS/RTPS headers add
// a few %).
//
// evaluate:
// 1. Frames. The map is in the LIO world (fixed at its initialisation), the truth in the scene's. The SE(3)
//    that puts the estimated trajectory onto the true one (Umeyama on the positions, as `thermolio-analyze
//    traj` aligns) moves every voxel into the scene.
// 2. Temperature error. Each voxel's position goes to the nearest scene surface within --tolerance-m
//    (Embree point query, the truth's own TemperatureField); its true temperature at the voxel's last
//    observation (the run's time of day then) is compared with the voxel's weighted mean. Voxels with no
//    surface that close are skipped and counted (LIO drift, mixed points at edges). The headline figure is
//    for ordinary surfaces; low-emissivity (< 0.5) and specular materials (galvanised steel, glass), whose
//    apparent temperature is mostly reflection and which a single-emissivity fusion cannot get right,
//    are reported apart.
// 3. Occlusion leaks (scenes with occluders: surfaces named *pillar*, or --occluder): a voxel on another
//    surface whose observations include the occluder's temperature. Two criteria, both reported:
//    (a) signature: the voxel's extreme observation towards the occluder (its min when the occluder is
//        colder) is closer to the occluder's true temperature than to the voxel's own;
//    (b) geometry: during the voxel's observation interval [first, last] (true camera poses at 50 Hz,
//        true rig) there were views in which the point was in the image but behind an occluder.
//    A leak is (a) with (b), where no pixel within 2 px of the point saw the sky in any of those views: the
//    sky (colder than anything at night) mixes into silhouettes against it (the wall's top edge) and gives
//    the same signature. (a) without (b) is mixing at an occluder's silhouette or a misregistration.
//    Per-observation data is not in the map, so (b) says a leak was possible, (a) that one happened.
// 4. Defects: for every round patch in the scene (moisture, delamination), the voxels on its face within
//    its outer radius + 0.15 m whose temperature differs from the median of a background ring (outer radius
//    + 0.15 .. + 0.6 m) in the defect's sense by >= 30 % of the true contrast; the distance from their
//    |dT|-weighted centroid to the true centre. The same on the true temperatures at the same voxels gives
//    what the coverage alone allows.
#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "clients/analyze/trajectory/Alignment.hpp"
#include "clients/analyze/trajectory/Association.hpp"
#include "clients/analyze/trajectory/TumTrajectory.hpp"
#include "common/camera/PinholeCamera.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/rig/RigCalibration.hpp"
#include "tests/bench/fusion_accuracy/SyntheticMap.hpp"
#include "tests/bench/fusion_accuracy/TruthWorld.hpp"
#include "tests/bench/fusion_accuracy/VoxelPly.hpp"

namespace {

using namespace thermolio;
using Json = nlohmann::ordered_json;

struct EvaluateOptions {
  std::string map_path, estimate_path, truth_dir, json_path, label;
  double tolerance_m = 0.05;             // voxel mean position to the nearest surface
  std::vector<std::string> occluders;    // surface names; empty: every surface whose name contains "pillar"
  double min_contrast_c = 2.0;           // leak test only where occluder and surface differ at least this much
  double contact_margin_m = 0.05;        // voxels this close to an occluder's bounding box are not tested
  double view_rate_hz = 50.0;            // camera poses tested in a voxel's observation interval
  std::size_t view_sample = 20000;       // voxels (besides every flagged one) given the geometric test
  std::string dump_dir;
  std::string errors_path;               // every matched voxel's error as text                  // defect voxels as text, for a look
  double edge_probe_m = 0.02;            // truth probed this far along the surface ...
  double edge_step_c = 0.5;              // ... a voxel where it changes more is at a sharp edge
  double defect_cell_m = 0.04;           // equal-area cells for the defect centroid
  double snapshot_bucket_s = 0.25;       // truth temperatures change < 1e-3 degC in this long
};

struct ErrorSummary {
  std::size_t count = 0;
  double rmse = 0, mean = 0, p95_abs = 0, within_0_5 = 0, max_abs = 0;
};

ErrorSummary summarize(const std::vector<double>& errors) {
  ErrorSummary s;
  s.count = errors.size();
  if (errors.empty()) return s;
  std::vector<double> abs_errors;
  abs_errors.reserve(errors.size());
  double sum = 0, sum2 = 0;
  std::size_t within = 0;
  for (double e : errors) {
    sum += e;
    sum2 += e * e;
    abs_errors.push_back(std::abs(e));
    if (std::abs(e) <= 0.5) ++within;
  }
  s.mean = sum / double(s.count);
  s.rmse = std::sqrt(sum2 / double(s.count));
  s.within_0_5 = double(within) / double(s.count);
  const std::size_t k = std::min(abs_errors.size() - 1, std::size_t(std::ceil(0.95 * double(abs_errors.size()))) - 1);
  std::nth_element(abs_errors.begin(), abs_errors.begin() + std::ptrdiff_t(k), abs_errors.end());
  s.p95_abs = abs_errors[k];
  s.max_abs = *std::max_element(abs_errors.begin(), abs_errors.end());
  return s;
}

Json to_json(const ErrorSummary& s) {
  Json j;
  j["count"] = s.count;
  j["rmse_c"] = s.rmse;
  j["mean_error_c"] = s.mean;
  j["p95_abs_error_c"] = s.p95_abs;
  j["within_0_5_c"] = s.within_0_5;
  j["max_abs_error_c"] = s.max_abs;
  return j;
}

void print_row(const std::string& name, const ErrorSummary& s) {
  std::printf("  %-34s %9zu %8.3f %+9.3f %8.3f %8.1f%%\n", name.c_str(), s.count, s.rmse, s.mean, s.p95_abs,
              100.0 * s.within_0_5);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The true body pose at a host stamp, from the 200 Hz truth (nullopt outside it).
class TruthPoses {
 public:
  explicit TruthPoses(const analyze::Trajectory& truth) : truth_(truth) {}
  std::optional<Eigen::Isometry3d> at(int64_t stamp_ns) const {
    if (truth_.empty() || stamp_ns < truth_.front().stamp_ns || stamp_ns > truth_.back().stamp_ns) return std::nullopt;
    auto it = std::lower_bound(truth_.begin(), truth_.end(), stamp_ns,
                               [](const analyze::StampedPose& p, int64_t s) { return p.stamp_ns < s; });
    if (it == truth_.begin()) return it->pose();
    return analyze::interpolate_pose(*(it - 1), *it, stamp_ns);
  }

 private:
  const analyze::Trajectory& truth_;
};

struct VoxelTruth {
  std::size_t index = 0;          // into the voxel list
  Eigen::Vector3f p_scene = Eigen::Vector3f::Zero();
  sim::ClosestSurfacePoint where;
  float truth_c = 0;
  double error_c = 0;
  bool low_emissivity = false;
  bool sharp = false;             // the truth changes by > edge_step_c within edge_probe_m
};

int evaluate(const EvaluateOptions& o) {
  const bench::TruthWorld tw = bench::load_truth_world(o.truth_dir);
  const sim::TruthRun& run = tw.run;
  const rig::RigCalibration& rig = tw.rig;
  const sim::SimulatedWorld& world = *tw.world;
  const sim::Scene& scene = world.scene();
  const sim::RayCaster& caster = world.caster();

  // 1. Alignment of the LIO world onto the scene.
  const analyze::Trajectory estimate = analyze::read_tum_trajectory(o.estimate_path);
  const analyze::Trajectory truth = analyze::read_tum_trajectory(o.truth_dir + "/trajectory.tum");
  const analyze::Association association = analyze::associate(estimate, truth, {});
  if (association.poses.size() < 3)
    throw std::runtime_error(o.estimate_path + ": fewer than 3 poses overlap the truth " + o.truth_dir);
  const analyze::Alignment alignment = analyze::align_positions(association.poses, 0.05);
  const Eigen::Isometry3d T = alignment.T_truth_estimate;
  double ate2 = 0;
  for (const auto& p : association.poses)
    ate2 += ((T * p.T_world_estimate).translation() - p.T_world_truth.translation()).squaredNorm();
  const double ate_rmse_m = std::sqrt(ate2 / double(association.poses.size()));
  const Eigen::Matrix3f R = T.rotation().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();

  const std::vector<fusion::VoxelRecord> voxels = bench::read_voxel_ply(o.map_path);

  // Snapshots of the temperature field, one per bucket of run time.
  std::map<int64_t, sim::TemperatureField::Snapshot> snapshots;
  auto snapshot = [&](double t_s) -> const sim::TemperatureField::Snapshot& {
    const int64_t bucket = int64_t(std::floor(t_s / o.snapshot_bucket_s));
    auto it = snapshots.find(bucket);
    if (it == snapshots.end())
      it = snapshots.emplace(bucket, world.field().at(world.time_of_day_h((double(bucket) + 0.5) * o.snapshot_bucket_s))).first;
    return it->second;
  };
  auto run_time_s = [&](int64_t stamp_ns) { return double(stamp_ns - run.epoch_ns) * 1e-9; };
  auto is_low_emissivity = [&](std::size_t surface) {
    const sim::Material& m = scene.material_of(surface);
    return m.specular || m.emissivity < 0.5;
  };

  // 2. Temperature error per voxel.
  std::vector<VoxelTruth> matched;
  matched.reserve(voxels.size());
  std::size_t no_surface = 0, fine_voxels = 0;
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const fusion::VoxelRecord& v = voxels[i];
    if (v.voxel_size_m > 0 && v.voxel_size_m < 0.01f) ++fine_voxels;
    const Eigen::Vector3f p = R * v.position_m + t;
    const auto c = caster.closest_point(p, float(o.tolerance_m));
    if (!c) {
      ++no_surface;
      continue;
    }
    VoxelTruth vt;
    vt.index = i;
    vt.p_scene = p;
    vt.where = *c;
    vt.truth_c = snapshot(run_time_s(v.last_ns)).sample(std::size_t(c->surface_id), c->point, c->normal).temperature_c;
    vt.error_c = double(v.temperature_c) - double(vt.truth_c);
    {
      // A step in the true field within a voxel's reach (a hard sun-shadow edge, a crack, a thin rail's lit
      // side): there the error says how sharp the map is, not how true its radiometry is.
      const auto& snap = snapshot(run_time_s(v.last_ns));
      const Eigen::Vector3f a = c->normal.unitOrthogonal(), b = c->normal.cross(a);
      for (const Eigen::Vector3f& dir : {a, Eigen::Vector3f(-a), b, Eigen::Vector3f(-b)}) {
        // The probe goes to whatever surface is nearest there: material boundaries and corners count too.
        const auto q = caster.closest_point(c->point + float(o.edge_probe_m) * dir, float(o.tolerance_m));
        if (!q) continue;
        const float probe = snap.sample(std::size_t(q->surface_id), q->point, q->normal).temperature_c;
        if (std::abs(probe - vt.truth_c) > o.edge_step_c) vt.sharp = true;
      }
    }
    vt.low_emissivity = is_low_emissivity(std::size_t(c->surface_id));
    matched.push_back(vt);
  }
  std::vector<double> ordinary, low_e, smooth;
  std::map<std::size_t, std::vector<double>> per_surface;
  std::map<std::string, std::vector<double>> per_observations;
  for (const VoxelTruth& m : matched) {
    (m.low_emissivity ? low_e : ordinary).push_back(m.error_c);
    if (!m.low_emissivity && !m.sharp) smooth.push_back(m.error_c);
    per_surface[std::size_t(m.where.surface_id)].push_back(m.error_c);
    if (m.low_emissivity) continue;
    const uint32_t n = voxels[m.index].observations;
    per_observations[n <= 1 ? "1 observation" : n <= 4 ? "2-4 observations" : ">= 5 observations"].push_back(m.error_c);
  }
  if (!o.errors_path.empty()) {
    std::ofstream out(o.errors_path);
    if (!out) throw std::runtime_error(o.errors_path + ": cannot write");
    out << "# x y z (scene frame) temperature_c truth_c error_c observations surface sharp\n";
    for (const VoxelTruth& m : matched)
      out << m.p_scene.x() << " " << m.p_scene.y() << " " << m.p_scene.z() << " " << voxels[m.index].temperature_c
          << " " << m.truth_c << " " << m.error_c << " " << voxels[m.index].observations << " "
          << scene.surface(std::size_t(m.where.surface_id)).name << " " << int(m.sharp) << "\n";
  }
  const ErrorSummary headline = summarize(ordinary);
  const ErrorSummary low_e_summary = summarize(low_e);

  Json report;
  report["label"] = o.label;
  report["map"] = o.map_path;
  report["estimate"] = o.estimate_path;
  report["truth"] = o.truth_dir;
  report["scene"] = scene.name();
  report["alignment"] = {{"method", analyze::to_string(alignment.method)},
                         {"associated_poses", association.poses.size()},
                         {"ate_rmse_m", ate_rmse_m}};
  report["voxels"] = {{"total", voxels.size()},
                      {"fine_voxels", fine_voxels},
                      {"matched", matched.size()},
                      {"no_surface_within_tolerance", no_surface},
                      {"tolerance_m", o.tolerance_m}};
  report["temperature_error"] = to_json(headline);
  report["temperature_error_away_from_sharp_edges"] = to_json(summarize(smooth));
  report["sharp_edge"] = {{"probe_m", o.edge_probe_m}, {"step_c", o.edge_step_c}};
  report["temperature_error_low_emissivity_specular"] = to_json(low_e_summary);
  Json surfaces = Json::array();
  for (const auto& [id, errors] : per_surface) {
    Json s = to_json(summarize(errors));
    s["surface"] = scene.surface(id).name;
    s["material"] = scene.material_of(id).name;
    s["emissivity"] = scene.material_of(id).emissivity;
    surfaces.push_back(s);
  }
  report["by_surface"] = surfaces;
  Json by_obs;
  for (const auto& [k, errors] : per_observations) by_obs[k] = to_json(summarize(errors));
  report["by_observations"] = by_obs;

  std::printf("fusion accuracy: %s  (scene %s, %zu voxels, %zu fine)\n", o.label.c_str(), scene.name().c_str(),
              voxels.size(), fine_voxels);
  std::printf("  alignment: %s, %zu poses, ATE RMSE %.3f m\n", analyze::to_string(alignment.method),
              association.poses.size(), ate_rmse_m);
  std::printf("  matched to a surface within %.0f mm: %zu, no surface: %zu (%.2f %%)\n", o.tolerance_m * 1e3,
              matched.size(), no_surface, voxels.empty() ? 0.0 : 100.0 * double(no_surface) / double(voxels.size()));
  std::printf("  %-34s %9s %8s %9s %8s %9s\n", "temperature error (degC)", "voxels", "RMSE", "mean", "p95|e|", "<=0.5");
  print_row("ordinary surfaces (headline)", headline);
  print_row("  ordinary, away from sharp edges", summarize(smooth));
  print_row("low-emissivity / specular", low_e_summary);
  for (const auto& [id, errors] : per_surface)
    print_row("  " + scene.surface(id).name + " (" + scene.material_of(id).name + ")", summarize(errors));
  for (const auto& [k, errors] : per_observations) print_row("  ordinary, " + k, summarize(errors));

  // 3. Occlusion leaks.
  std::set<int32_t> occluders;
  for (std::size_t s = 0; s < scene.surface_count(); ++s) {
    const std::string& name = scene.surface(s).name;
    const bool named = o.occluders.empty() ? name.find("pillar") != std::string::npos
                                           : std::find(o.occluders.begin(), o.occluders.end(), name) != o.occluders.end();
    if (named) occluders.insert(int32_t(s));
  }
  if (!occluders.empty()) {
    const camera::PinholeCamera camera(rig.camera.intrinsics);
    const Eigen::Isometry3d T_body_cam = rig.T_imu_lidar * rig.T_cam_lidar.inverse();
    const TruthPoses truth_poses(truth);
    // In-image views of p in [first, last] and how many of them an occluder hid.
    // Also: views in which a pixel within 2 px of p's projection saw the sky (a silhouette against the
    // sky: bilinear mixing there pulls towards the sky, which a min/max signature cannot tell apart).
    struct Views {
      int in_view = 0, occluded = 0, sky_adjacent = 0;
    };
    auto views = [&](const Eigen::Vector3f& p, int64_t first_ns, int64_t last_ns, bool check_sky) {
      Views r;
      const int64_t step_ns = int64_t(1e9 / o.view_rate_hz);
      for (int64_t s = first_ns; s <= last_ns + step_ns / 2; s += step_ns) {
        const auto T_world_body = truth_poses.at(std::min(s, last_ns));
        if (!T_world_body) continue;
        const Eigen::Isometry3d T_world_cam = *T_world_body * T_body_cam;
        const auto pixel = camera.project(T_world_cam.inverse() * p.cast<double>());
        if (!pixel) continue;
        ++r.in_view;
        const Eigen::Vector3f origin = T_world_cam.translation().cast<float>();
        const float distance = (p - origin).norm();
        const sim::RayHit hit = caster.intersect(sim::Ray{origin, (p - origin) / distance}, distance - 0.05f);
        if (hit.hit() && occluders.count(hit.surface_id)) ++r.occluded;
        if (!check_sky) continue;
        for (const Eigen::Vector2d& d : {Eigen::Vector2d(2, 0), Eigen::Vector2d(-2, 0), Eigen::Vector2d(0, 2), Eigen::Vector2d(0, -2)}) {
          const auto ray = camera.unproject(*pixel + d);
          if (!ray) continue;
          const Eigen::Vector3f dir = (T_world_cam.rotation() * *ray).cast<float>().normalized();
          if (!caster.intersect(sim::Ray{origin, dir}, 1000.0f).hit()) {
            ++r.sky_adjacent;
            break;
          }
        }
      }
      return r;
    };
    // Voxels touching an occluder (the ground at a column's foot) hold points of both surfaces: not leaks.
    std::vector<Eigen::AlignedBox3f> contact;
    for (int32_t occ : occluders) {
      Eigen::AlignedBox3f box;
      for (const Eigen::Vector3f& v : scene.mesh(std::size_t(occ)).vertices) box.extend(v);
      box.min().array() -= float(o.contact_margin_m);
      box.max().array() += float(o.contact_margin_m);
      contact.push_back(box);
    }
    std::size_t contact_zone = 0;
    std::size_t eligible = 0, signature = 0, mean_closer = 0, leaks = 0, silhouette = 0, sky_silhouette = 0,
                leaks_or_sky = 0;
    std::size_t sampled = 0, sampled_exposed = 0;
    Json examples = Json::array();
    const std::size_t background_total = std::count_if(matched.begin(), matched.end(), [&](const VoxelTruth& m) {
      return !occluders.count(m.where.surface_id) && !m.low_emissivity;
    });
    const std::size_t sample_every = std::max<std::size_t>(1, background_total / std::max<std::size_t>(1, o.view_sample));
    std::size_t background_seen = 0;
    for (const VoxelTruth& m : matched) {
      if (occluders.count(m.where.surface_id) || m.low_emissivity) continue;
      if (std::any_of(contact.begin(), contact.end(), [&](const Eigen::AlignedBox3f& b) { return b.contains(m.p_scene); })) {
        ++contact_zone;
        continue;
      }
      const fusion::VoxelRecord& v = voxels[m.index];
      const auto& snap = snapshot(run_time_s(v.last_ns));
      bool is_eligible = false, has_signature = false, has_mean = false;
      for (int32_t occ : occluders) {
        const double t_occ = snap.material_temperature_c(scene.surface(std::size_t(occ)).material_index);
        if (std::abs(t_occ - m.truth_c) < o.min_contrast_c) continue;
        is_eligible = true;
        const double extreme = t_occ < m.truth_c ? v.temperature_min_c : v.temperature_max_c;
        if (std::abs(extreme - t_occ) < std::abs(extreme - m.truth_c)) has_signature = true;
        if (std::abs(v.temperature_c - t_occ) < std::abs(v.temperature_c - m.truth_c)) has_mean = true;
      }
      const bool in_sample = (background_seen++ % sample_every) == 0;
      if (!is_eligible) continue;
      ++eligible;
      if (has_mean) ++mean_closer;
      if (!has_signature && !in_sample) continue;
      const Views seen = views(m.p_scene, v.first_ns, v.last_ns, has_signature);
      const int in_view = seen.in_view, occluded = seen.occluded;
      if (in_sample) {
        ++sampled;
        if (occluded > 0) ++sampled_exposed;
      }
      if (!has_signature) continue;
      ++signature;
      if (seen.sky_adjacent > 0) ++sky_silhouette;
      if (occluded > 0 && seen.sky_adjacent == 0) ++leaks;
      else if (occluded > 0) ++leaks_or_sky;
      else if (seen.sky_adjacent == 0) ++silhouette;
      if (examples.size() < 20)
        examples.push_back({{"position_m", {m.p_scene.x(), m.p_scene.y(), m.p_scene.z()}},
                            {"surface", scene.surface(std::size_t(m.where.surface_id)).name},
                            {"temperature_c", v.temperature_c},
                            {"min_c", v.temperature_min_c},
                            {"max_c", v.temperature_max_c},
                            {"truth_c", m.truth_c},
                            {"observations", v.observations},
                            {"in_view", in_view},
                            {"occluded_views", occluded},
                            {"sky_adjacent_views", seen.sky_adjacent}});
    }
    std::vector<std::string> names;
    for (int32_t occ : occluders) names.push_back(scene.surface(std::size_t(occ)).name);
    report["occlusion"] = {{"occluders", names},
                           {"contact_zone_voxels_skipped", contact_zone},
                           {"contact_margin_m", o.contact_margin_m},
                           {"eligible_voxels", eligible},
                           {"leak_signature_voxels", signature},
                           {"leaks_signature_and_occluded_view", leaks},
                           {"signature_without_occluded_view", silhouette},
                           {"signature_at_sky_silhouette", sky_silhouette},
                           {"occluded_and_sky_adjacent", leaks_or_sky},
                           {"mean_closer_to_occluder", mean_closer},
                           {"sampled_for_exposure", sampled},
                           {"sampled_with_occluded_views", sampled_exposed},
                           {"examples", examples}};
    std::printf("  occlusion (occluders:");
    for (const auto& n : names) std::printf(" %s", n.c_str());
    std::printf("): %zu voxels >= %.1f degC from the occluder (%zu within %.0f mm of one skipped)\n", eligible,
                o.min_contrast_c, contact_zone, o.contact_margin_m * 1e3);
    std::printf("    exposed (had views hidden by an occluder in their observation interval): %zu of %zu sampled (%.1f %%)\n",
                sampled_exposed, sampled, sampled ? 100.0 * double(sampled_exposed) / double(sampled) : 0.0);
    std::printf("    leak signature (extreme observation nearer the occluder): %zu\n", signature);
    std::printf("      LEAKS (signature, an occluded view, never next to the sky): %zu\n", leaks);
    std::printf("      signature next to the sky in some view (sky silhouette mixing): %zu (%zu of them also occluded)\n",
                sky_silhouette, leaks_or_sky);
    std::printf("      signature, never occluded nor next to the sky (occluder silhouette / misregistration): %zu\n", silhouette);
    std::printf("    voxel mean nearer the occluder than its own truth: %zu\n", mean_closer);
  }

  // 4. Defect localisation.
  Json defects = Json::array();
  const auto& specs = scene.description().defects;
  for (std::size_t d = 0; d < specs.size(); ++d) {
    const sim::DefectSpec& def = specs[d];
    if (def.kind == sim::DefectKind::kCrack || (def.to_m - def.from_m).norm() > 1e-9) continue;  // round patches
    const Eigen::Vector3f centre = def.from_m.cast<float>();
    const double outer = def.half_width_m + def.edge_softness_m / 2;
    const Eigen::Vector3f face_normal = def.normal.cast<float>().normalized();
    auto near_other_defect = [&](const Eigen::Vector3f& p) {
      for (std::size_t k = 0; k < specs.size(); ++k) {
        if (k == d || specs[k].surface_index != def.surface_index) continue;
        const Eigen::Vector3f a = specs[k].from_m.cast<float>(), b = specs[k].to_m.cast<float>();
        const Eigen::Vector3f ab = b - a;
        const float s = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0f, 1.0f) : 0.0f;
        if ((p - (a + s * ab)).norm() < specs[k].half_width_m + specs[k].edge_softness_m / 2 + 0.05) return true;
      }
      return false;
    };
    std::vector<const VoxelTruth*> inner, ring;
    std::vector<double> ring_est, ring_true;
    for (const VoxelTruth& m : matched) {
      if (std::size_t(m.where.surface_id) != def.surface_index) continue;
      if (def.normal.norm() > 0 && m.where.normal.dot(face_normal) < 0.5f) continue;
      const double dist = (m.p_scene - centre).norm();
      if (dist <= outer + 0.15) {
        inner.push_back(&m);
      } else if (dist <= outer + 0.6 && !near_other_defect(m.p_scene)) {
        ring.push_back(&m);
        ring_est.push_back(voxels[m.index].temperature_c);
        ring_true.push_back(m.truth_c);
      }
    }
    Json j;
    j["surface"] = scene.surface(def.surface_index).name;
    j["kind"] = def.kind == sim::DefectKind::kMoisture ? "moisture" : "delamination";
    j["centre_m"] = {centre.x(), centre.y(), centre.z()};
    j["outer_radius_m"] = outer;
    j["inner_voxels"] = inner.size();
    j["ring_voxels"] = ring.size();
    const double disc_area = M_PI * outer * outer;
    std::printf("  defect %s on %s at (%.2f, %.2f, %.2f) r %.2f m: ", j["kind"].get<std::string>().c_str(),
                j["surface"].get<std::string>().c_str(), centre.x(), centre.y(), centre.z(), outer);
    if (inner.size() < 10 || ring.size() < 20) {
      j["status"] = "not observed";
      std::printf("not observed (%zu voxels on it, %zu in the background ring)\n", inner.size(), ring.size());
      defects.push_back(j);
      continue;
    }
    const double bg_est = median(ring_est), bg_true = median(ring_true);
    const auto c = caster.closest_point(centre, 0.06f);
    const double t_centre = c ? snapshot(run_time_s(voxels[inner.front()->index].last_ns))
                                    .sample(std::size_t(c->surface_id), c->point, c->normal).temperature_c
                              : std::nan("");
    const double expected = t_centre - bg_true;
    j["true_contrast_c"] = expected;
    j["background_c"] = bg_est;
    j["background_true_c"] = bg_true;
    if (!(std::abs(expected) >= 0.3)) {
      j["status"] = "no contrast now";
      std::printf("true contrast %.2f degC: too small to locate\n", expected);
      defects.push_back(j);
      continue;
    }
    const double sign = expected > 0 ? 1.0 : -1.0;
    if (!o.dump_dir.empty()) {
      std::ofstream dump(o.dump_dir + "/defect" + std::to_string(d) + ".txt");
      dump << "# x y z temperature_c truth_c (scene frame; background " << bg_est << ", true " << bg_true << ")\n";
      for (const VoxelTruth* m : inner)
        dump << m->p_scene.x() << " " << m->p_scene.y() << " " << m->p_scene.z() << " "
             << voxels[m->index].temperature_c << " " << m->truth_c << "\n";
    }
    // Voxels are denser where the rig saw more (and stack up with position noise), so the centroid is
    // taken over equal-area cells of the face plane: each cell's mean contrast at its mean position.
    Eigen::Vector3d n = face_normal.cast<double>();
    if (def.normal.norm() == 0) {
      n = Eigen::Vector3d::Zero();
      for (const VoxelTruth* m : inner) n += m->where.normal.cast<double>();
      n.normalize();
    }
    const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u);
    struct Cell {
      Eigen::Vector3d sum_p = Eigen::Vector3d::Zero();
      double sum_est = 0, sum_true = 0;
      int count = 0;
    };
    std::map<std::pair<int, int>, Cell> cells;
    for (const VoxelTruth* m : inner) {
      const Eigen::Vector3d q = (m->p_scene - centre).cast<double>();
      Cell& cell = cells[{int(std::floor(q.dot(u) / o.defect_cell_m)), int(std::floor(q.dot(w) / o.defect_cell_m))}];
      cell.sum_p += m->p_scene.cast<double>();
      cell.sum_est += voxels[m->index].temperature_c - bg_est;
      cell.sum_true += m->truth_c - bg_true;
      ++cell.count;
    }
    std::size_t disc_cells = 0;
    for (const auto& [key, cell] : cells)
      if (((cell.sum_p / cell.count).cast<float>() - centre).norm() <= outer) ++disc_cells;
    j["coverage"] = std::min(1.0, double(disc_cells) * o.defect_cell_m * o.defect_cell_m / disc_area);
    auto centroid = [&](bool use_truth, std::size_t& count, double& peak) -> std::optional<Eigen::Vector3d> {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double wsum = 0;
      count = 0;
      peak = 0;
      for (const auto& [key, cell] : cells) {
        const double dt = (use_truth ? cell.sum_true : cell.sum_est) / cell.count * sign;
        if (dt < 0.3 * std::abs(expected)) continue;
        sum += dt * cell.sum_p / cell.count;
        wsum += dt;
        ++count;
        peak = std::max(peak, dt);
      }
      if (wsum <= 0) return std::nullopt;
      return sum / wsum;
    };
    std::size_t n_est = 0, n_true = 0;
    double peak_est = 0, peak_true = 0;
    const auto est = centroid(false, n_est, peak_est);
    const auto tru = centroid(true, n_true, peak_true);
    j["anomalous_cells"] = n_est;
    j["cell_m"] = o.defect_cell_m;
    j["peak_contrast_c"] = sign * peak_est;
    if (est) {
      const Eigen::Vector3d e = *est;
      j["centroid_m"] = {e.x(), e.y(), e.z()};
      j["centroid_error_m"] = (e - centre.cast<double>()).norm();
    }
    if (tru) j["truth_sampled_centroid_error_m"] = (*tru - centre.cast<double>()).norm();
    j["status"] = est ? "located" : "not found";
    std::printf("true dT %+.2f, measured peak %+.2f degC, %zu anomalous %.0f mm cells, coverage %.0f %%; centroid error %s"
                " (truth at the same voxels: %s)\n",
                expected, sign * peak_est, n_est, o.defect_cell_m * 1e3, 100.0 * j["coverage"].get<double>(),
                est ? (std::to_string(int(std::lround(j["centroid_error_m"].get<double>() * 1000))) + " mm").c_str() : "-",
                tru ? (std::to_string(int(std::lround(j["truth_sampled_centroid_error_m"].get<double>() * 1000))) + " mm").c_str()
                    : "-");
    defects.push_back(j);
  }
  report["defects"] = defects;

  if (!o.json_path.empty()) {
    std::ofstream out(o.json_path);
    if (!out) throw std::runtime_error(o.json_path + ": cannot write");
    out << report.dump(2) << "\n";
  }
  std::printf("JSON %s\n", report.dump().c_str());
  return 0;
}

// The truth folder's rig.yaml states K and B against the simulated camera's TRUE spectral response but
// does not carry that response, so a daemon given it as is assumes the rectangular 8-14 um band and reads
// every surface several degC cold (about -6 degC at 30 degC). The true calibration is that rig plus the
// response (tabulated, as the simulator's imager uses it).
// A copy of a rig with T_cam_lidar moved by a known error: rotation_deg about a fixed oblique axis (camera
// x and y: tilt and pan at once) and translation_m along a fixed oblique direction.
int perturb_rig(const std::string& in, const std::string& out, double rotation_deg, double translation_m) {
  rig::RigCalibration r = rig::RigCalibration::load_file(in);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d direction = Eigen::Vector3d(1, -1, 1).normalized();
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.linear() = Eigen::AngleAxisd(rotation_deg * M_PI / 180.0, axis).toRotationMatrix();
  delta.translation() = translation_m * direction;
  r.T_cam_lidar = delta * r.T_cam_lidar;  // the error is in the camera frame
  r.save_file(out);
  std::printf("%s: T_cam_lidar of %s rotated %.3f deg about camera (1,1,0)/sqrt2, moved %.3f m along (1,-1,1)/sqrt3\n",
              out.c_str(), in.c_str(), rotation_deg, translation_m);
  return 0;
}

int topic_rate(const std::vector<std::string>& files, const std::vector<std::string>& topics,
               const std::string& json_path, double data_span_s) {
  struct Count {
    std::size_t messages = 0;
    std::uint64_t bytes = 0;
  };
  std::map<std::string, Count> counts;
  for (const auto& topic : topics) counts[topic];
  std::uint64_t first = UINT64_MAX, last = 0;
  for (const std::string& file : files) {
    const mcap::McapReader reader(file);
    mcap::MessageCursor cursor = reader.messages();
    while (const mcap::MessageView* m = cursor.next()) {
      const auto channel = reader.channels().find(m->channel_id);
      if (channel == reader.channels().end()) continue;
      const auto it = counts.find(channel->second.topic);
      if (it == counts.end()) continue;
      ++it->second.messages;
      it->second.bytes += m->data.size();
      first = std::min(first, m->log_time_ns);
      last = std::max(last, m->log_time_ns);
    }
    if (!cursor.error().empty()) std::fprintf(stderr, "%s: %s (counted up to there)\n", file.c_str(), cursor.error().c_str());
  }
  // Over the receive-time span, or over the replayed data's length when given (a replay that fell behind
  // real time spreads the same bytes over a longer receive span).
  const double receive_span_s = last > first ? double(last - first) * 1e-9 : 0.0;
  const double span_s = data_span_s > 0 ? data_span_s : receive_span_s;
  Json j;
  j["receive_span_s"] = receive_span_s;
  j["span_s"] = span_s;
  std::uint64_t total = 0;
  std::printf("  %-24s %9s %12s %12s %9s\n", "topic", "messages", "bytes", "bytes/s", "Mbit/s");
  for (const auto& [topic, c] : counts) {
    const double rate = span_s > 0 ? double(c.bytes) / span_s : 0.0;
    j["topics"][topic] = {{"messages", c.messages}, {"bytes", c.bytes}, {"bytes_per_s", rate}, {"mbit_s", rate * 8e-6}};
    std::printf("  %-24s %9zu %12llu %12.0f %9.3f\n", topic.c_str(), c.messages, (unsigned long long)c.bytes, rate,
                rate * 8e-6);
    total += c.bytes;
  }
  const double total_rate = span_s > 0 ? double(total) / span_s : 0.0;
  j["total_bytes_per_s"] = total_rate;
  j["total_mbit_s"] = total_rate * 8e-6;
  std::printf("  %-24s %9s %12llu %12.0f %9.3f   over %.1f s (%s; receive span %.1f s)\n", "total", "",
              (unsigned long long)total, total_rate, total_rate * 8e-6, span_s,
              data_span_s > 0 ? "the data's length" : "receive time", receive_span_s);
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    if (!out) throw std::runtime_error(json_path + ": cannot write");
    out << j.dump(2) << "\n";
  }
  std::printf("JSON %s\n", j.dump().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_fusion_accuracy: the thermal map against the simulator's truth (issue 5, section 5)"};
  app.require_subcommand(1);
  EvaluateOptions o;
  auto* ev = app.add_subcommand("evaluate", "Temperature error, occlusion leaks and defect localisation of a map");
  ev->add_option("--map", o.map_path, "The daemon's --map-out PLY")->required()->check(CLI::ExistingFile);
  ev->add_option("--trajectory", o.estimate_path, "The daemon's --trajectory-out TUM")->required()->check(CLI::ExistingFile);
  ev->add_option("--truth", o.truth_dir, "The recording's FILE.truth folder")->required()->check(CLI::ExistingDirectory);
  ev->add_option("--json", o.json_path, "Also write the report here");
  ev->add_option("--label", o.label, "Name of this run in the report");
  ev->add_option("--tolerance-m", o.tolerance_m, "Voxel to nearest surface")->capture_default_str();
  ev->add_option("--occluder", o.occluders, "Occluding surfaces (default: names containing 'pillar')");
  ev->add_option("--min-contrast-c", o.min_contrast_c, "Leak test where occluder and surface differ this much")
      ->capture_default_str();
  ev->add_option("--contact-margin-m", o.contact_margin_m, "Skip voxels this close to an occluder's box")
      ->capture_default_str();
  ev->add_option("--errors-out", o.errors_path, "Write every matched voxel's error (scene frame) here");
  ev->add_option("--dump-dir", o.dump_dir, "Write each defect's voxels (scene frame) here")->check(CLI::ExistingDirectory);
  ev->add_option("--view-sample", o.view_sample, "Voxels sampled for the exposure figure")->capture_default_str();
  std::string rig_in, rig_out;
  double rotation_deg = 1.0, translation_m = 0.02;
  auto* pr = app.add_subcommand("perturb-rig", "Write a rig copy with a known T_cam_lidar error");
  pr->add_option("--in", rig_in, "rig.yaml")->required()->check(CLI::ExistingFile);
  pr->add_option("--out", rig_out, "perturbed copy")->required();
  pr->add_option("--rotation-deg", rotation_deg)->capture_default_str();
  pr->add_option("--translation-m", translation_m)->capture_default_str();
  std::vector<std::string> rate_files, rate_topics{"thermolio/cloud", "thermolio/map_tile"};
  std::string rate_json;
  double rate_span_s = 0;
  auto* tr = app.add_subcommand("topic-rate", "Bytes/s of topics in recordings (what a subscriber received)");
  tr->add_option("files", rate_files, "MCAP files")->required()->check(CLI::ExistingFile);
  tr->add_option("--topics", rate_topics, "Full topic names")->capture_default_str();
  tr->add_option("--json", rate_json, "Also write the figures here");
  tr->add_option("--span-s", rate_span_s, "Divide by this many seconds (the replayed data's length) instead of the receive span");
  bench::SyntheticMapConfig sc;
  std::string syn_truth, syn_map, syn_est;
  auto* sy = app.add_subcommand("synthetic", "A map straight from the truth (checks this tool; see SyntheticMap.hpp)");
  sy->add_option("--truth", syn_truth, "FILE.truth")->required()->check(CLI::ExistingDirectory);
  sy->add_option("--map", syn_map, "PLY to write")->required();
  sy->add_option("--trajectory", syn_est, "TUM to write")->required();
  sy->add_option("--noise-c", sc.noise_c, "Per-observation temperature noise, 1 sigma")->capture_default_str();
  sy->add_option("--position-noise-m", sc.position_noise_m, "Per-observation position noise")->capture_default_str();
  sy->add_option("--frame-step-s", sc.frame_step_s)->capture_default_str();
  sy->add_option("--pixel-step-px", sc.pixel_step_px)->capture_default_str()->check(CLI::Range(1, 64));
  sy->add_flag("--leak-occluded", sc.leak_occluded, "Paint what occluders hide with their temperature");
  std::string air_truth;
  auto* air = app.add_subcommand("air-temperature", "The scene's air temperature at the run's start (degC): what diffuse "
                                 "walls reflect in the simulator, the reflected temperature an inspector would set");
  air->add_option("--truth", air_truth, "FILE.truth")->required()->check(CLI::ExistingDirectory);
  bool air_sky = false;
  air->add_flag("--sky", air_sky, "The sky's temperature instead (what upward faces reflect)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (air->parsed()) {
      const bench::TruthWorld tw = bench::load_truth_world(air_truth);
      const auto now = tw.world->field().at(tw.world->time_of_day_h(0.0));
      std::printf("%.2f\n", air_sky ? now.sky_temperature_c() : now.ambient_temperature_c());
      return 0;
    }
    if (sy->parsed()) {
      bench::write_synthetic_map(syn_truth, syn_map, syn_est, sc);
      return 0;
    }
    if (ev->parsed()) return evaluate(o);
    if (tr->parsed()) return topic_rate(rate_files, rate_topics, rate_json, rate_span_s);
    return perturb_rig(rig_in, rig_out, rotation_deg, translation_m);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_fusion_accuracy: %s\n", e.what());
    return 2;
  }
}
