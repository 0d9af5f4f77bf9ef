#include "clients/analyze/align/SessionAligner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <optional>

#include "clients/analyze/align/AlignCloud.hpp"
#include "clients/analyze/align/CloudNormals.hpp"
#include "clients/analyze/align/PoseMath.hpp"
#include "clients/analyze/align/SurfaceAgreement.hpp"

namespace thermolio::analyze::align {

namespace {

// Fewer points than this after thinning: nothing to register (a map of a few square metres).
constexpr std::size_t kMinCoarsePoints = 50;

}  // namespace

void AlignConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  if (!(fine_leaf_m < coarse_leaf_m))
    config::refuse(where, "fine_leaf_m", fine_leaf_m, "must be below coarse_leaf_m");
  if (!(fine_normal_radius_m > fine_leaf_m))
    config::refuse(where, "fine_normal_radius_m", fine_normal_radius_m, "must be above fine_leaf_m");
  if (!(coarse_normal_radius_m > coarse_leaf_m))
    config::refuse(where, "coarse_normal_radius_m", coarse_normal_radius_m, "must be above coarse_leaf_m");
}

SessionAligner::SessionAligner(const AlignConfig& config) : config_(config) { config_.validate(); }

AlignResult SessionAligner::align(const SessionMap& a, const SessionMap& b) const {
  const AlignConfig& c = config_;
  AlignResult result;
  const auto report = [&](std::string_view line) {
    if (progress_) progress_(line);
  };
  auto started = std::chrono::steady_clock::now();
  std::clock_t started_cpu = std::clock();
  std::string stage_name;
  const auto begin_stage = [&](const std::string& name, std::string_view line) {
    started = std::chrono::steady_clock::now();
    started_cpu = std::clock();
    stage_name = name;
    report(line);
  };
  const auto end_stage = [&] {
    result.stages.push_back(
        {stage_name, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
         static_cast<double>(std::clock() - started_cpu) / CLOCKS_PER_SEC});
  };

  // 1. The levels and their normals.
  begin_stage("thin", "thinning the maps");
  AlignCloud a_fine = thin_voxels(a.voxels, static_cast<float>(c.fine_leaf_m), a.trajectory);
  AlignCloud b_fine = thin_voxels(b.voxels, static_cast<float>(c.fine_leaf_m), b.trajectory);
  AlignCloud a_coarse = thin_cloud(a_fine, static_cast<float>(c.coarse_leaf_m));
  AlignCloud b_coarse = thin_cloud(b_fine, static_cast<float>(c.coarse_leaf_m));
  result.fine_points_a = a_fine.size();
  result.fine_points_b = b_fine.size();
  result.coarse_points_a = a_coarse.size();
  result.coarse_points_b = b_coarse.size();
  end_stage();
  for (const auto& [session, coarse] : {std::pair{&a, &a_coarse}, std::pair{&b, &b_coarse}}) {
    if (coarse->size() >= kMinCoarsePoints) continue;
    char why[512];
    std::snprintf(why, sizeof why, "session %s: only %zu points at %.2f m, too small a map to register",
                  session->name.c_str(), coarse->size(), c.coarse_leaf_m);
    result.refusals.push_back(why);
  }
  if (!result.refusals.empty()) return result;
  begin_stage("normals", "surface normals");
  estimate_normals(a_coarse, c.coarse_normal_radius_m);
  estimate_normals(b_coarse, c.coarse_normal_radius_m);
  estimate_normals(a_fine, c.fine_normal_radius_m);
  estimate_normals(b_fine, c.fine_normal_radius_m);
  end_stage();

  // 2. Global search.
  begin_stage("global", "global search (FPFH keypoints, yaw sweep)");
  const GlobalSearchResult global = GlobalSearch(c.global).search(a_coarse, b_coarse);
  end_stage();
  result.keypoints_a = global.keypoints_a;
  result.keypoints_b = global.keypoints_b;
  result.pairs = global.pairs;
  for (const PoseHypothesis& h : global.hypotheses) result.hypotheses.push_back({h, {}, false, 0.0});
  if (global.hypotheses.empty()) {
    result.refusals.push_back("no pose found: no keypoints of the two sessions agree on one (" +
                              std::to_string(global.keypoints_a) + " and " +
                              std::to_string(global.keypoints_b) + " keypoints, " +
                              std::to_string(global.pairs) + " candidate pairs)");
    return result;
  }

  // 3. Coarse GICP of the best poses. Hypotheses it brings to one pose are one basin, represented by the
  // best supported of them (they come best first); the basin laying most of B onto A goes on to the fine
  // level from its best member's coarse pose.
  begin_stage("gicp_coarse", "GICP on the coarse level");
  FineRegistration gicp(c.gicp, a_coarse, b_coarse, a_fine, b_fine);
  const SurfaceIndex a_coarse_index(a_coarse);
  const AgreementTolerance coarse_tolerance{c.coarse_neighbour_distance_m, c.coarse_surface_distance_m};
  const auto same_pose = [&](const Eigen::Isometry3d& x, const Eigen::Isometry3d& y) {
    return rms_displacement_m<Eigen::Vector3f>(b_coarse.points_m, x, y) < c.global.hypothesis_separation_m;
  };
  const std::size_t refine =
      std::min<std::size_t>(result.hypotheses.size(), static_cast<std::size_t>(c.refined_hypotheses));
  std::vector<int> iterations(refine, 0);
  int start = -1;  // the member of the chosen basin with the best coarse overlap
  for (std::size_t i = 0; i < refine; ++i) {
    HypothesisOutcome& h = result.hypotheses[i];
    const RefinementStep step = gicp.refine_coarse(h.global.a_from_b);
    h.coarse = step.a_from_b;
    h.refined = true;
    h.coarse_overlap_fraction =
        a_coarse_index.agreement(b_coarse, h.coarse, coarse_tolerance).overlap_fraction;
    iterations[i] = step.iterations;
    for (std::size_t j = 0; j < i && h.joins < 0; ++j) {
      const HypothesisOutcome& earlier = result.hypotheses[j];
      if (earlier.joins < 0 && same_pose(h.coarse, earlier.coarse)) h.joins = static_cast<int>(j);
    }
    if (start < 0 || h.coarse_overlap_fraction >
                         result.hypotheses[static_cast<std::size_t>(start)].coarse_overlap_fraction) {
      start = static_cast<int>(i);
      result.chosen_hypothesis = h.joins < 0 ? static_cast<int>(i) : h.joins;
    }
  }
  end_stage();
  const HypothesisOutcome& chosen = result.hypotheses[static_cast<std::size_t>(result.chosen_hypothesis)];
  const HypothesisOutcome& fine_start = result.hypotheses[static_cast<std::size_t>(start)];
  result.coarse_iterations = iterations[static_cast<std::size_t>(start)];

  // The runner-up: the best-supported pose of another basin (or not refined, and elsewhere).
  AlignmentFigures& f = result.figures;
  f.global_support = chosen.global.inlier_keypoints;
  for (std::size_t i = 0; i < result.hypotheses.size(); ++i) {
    const HypothesisOutcome& h = result.hypotheses[i];
    const int basin = h.joins < 0 ? static_cast<int>(i) : h.joins;
    if (basin == result.chosen_hypothesis) continue;
    if (same_pose(h.refined ? h.coarse : h.global.a_from_b, fine_start.coarse)) continue;
    f.runner_up_support = std::max(f.runner_up_support, h.global.inlier_keypoints);
  }
  f.peak_ratio = f.runner_up_support == 0
                     ? std::numeric_limits<double>::infinity()
                     : static_cast<double>(f.global_support) / static_cast<double>(f.runner_up_support);

  // 4. Fine GICP.
  begin_stage("gicp_fine", "GICP on the fine level");
  const RefinementStep fine = gicp.refine_fine(fine_start.coarse);
  result.a_from_b = fine.a_from_b;
  result.fine_iterations = fine.iterations;
  end_stage();

  // 5. The figures and the verdict.
  begin_stage("checks", "checking the alignment (overlap, constraint, free space)");
  const SurfaceIndex a_fine_index(a_fine);
  f.agreement =
      a_fine_index.agreement(b_fine, result.a_from_b, {c.neighbour_distance_m, c.surface_distance_m});
  // The structure: B's points whose neighbourhood is not flat (edges, corners, posts, steps).
  AlignCloud structure;
  for (std::size_t i = 0; i < b_fine.size(); ++i)
    if (b_fine.curvature[i] > c.structure_min_curvature) structure.points_m.push_back(b_fine.points_m[i]);
  f.structure =
      a_fine_index.agreement(structure, result.a_from_b, {c.neighbour_distance_m, c.surface_distance_m});
  f.structure_ratio =
      f.agreement.overlap_fraction > 0 ? f.structure.overlap_fraction / f.agreement.overlap_fraction : 0;
  f.yaw_deg = yaw_deg_of(result.a_from_b);
  f.tilt_deg = std::acos(std::clamp(result.a_from_b.linear()(2, 2), -1.0, 1.0)) * kDegPerRad;
  f.refinement_turn_deg = std::abs(wrapped_deg(f.yaw_deg - chosen.global.yaw_deg));
  f.refinement_shift_m =
      rms_displacement_m<Eigen::Vector3f>(b_fine.points_m, result.a_from_b, chosen.global.a_from_b);
  if (a_fine.has_viewpoints() && b_fine.has_viewpoints()) {
    f.a_sees_through_b = free_space_conflicts(a_fine, b_fine, result.a_from_b, c.free_space);
    f.b_sees_through_a = free_space_conflicts(b_fine, a_fine, result.a_from_b.inverse(), c.free_space);
    if (f.a_sees_through_b->rays == 0 || f.b_sees_through_a->rays == 0)
      result.warnings.push_back("free-space check: no usable ray in " +
                                (f.a_sees_through_b->rays == 0 ? a.name : b.name) +
                                " (its map's stamps do not fall within its trajectory)");
  } else {
    result.warnings.push_back("free-space check skipped: " + (a_fine.has_viewpoints() ? b.name : a.name) +
                              " has no trajectory (the other checks still apply)");
  }
  end_stage();
  result.refusals = refusal_reasons(f, c.accept);
  result.trustworthy = result.refusals.empty();
  return result;
}

}  // namespace thermolio::analyze::align
