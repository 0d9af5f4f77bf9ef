#include "clients/analyze/align/GlobalSearch.hpp"

#include <pcl/features/fpfh.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "clients/analyze/align/PclCloud.hpp"
#include "clients/analyze/align/PoseMath.hpp"
#include "common/geometry/VoxelGrid.hpp"

namespace thermolio::analyze::align {

namespace {

// The points of `cloud` that are not flat, evenly thinned to at most max_count (every k-th, in cloud order:
// deterministic).
std::vector<int> select_keypoints(const AlignCloud& cloud, double min_curvature, int max_count) {
  std::vector<int> all;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.normals[i] != Eigen::Vector3f::Zero() && cloud.curvature[i] > min_curvature)
      all.push_back(static_cast<int>(i));
  if (all.size() <= static_cast<std::size_t>(max_count)) return all;
  std::vector<int> kept(static_cast<std::size_t>(max_count));
  for (std::size_t k = 0; k < kept.size(); ++k) kept[k] = all[k * all.size() / kept.size()];
  return kept;
}

// FPFH of the keypoints over the points that have a normal. Features come back in keypoint order; a
// keypoint whose histogram is not finite keeps NaN in it (the matching skips it).
pcl::PointCloud<pcl::FPFHSignature33> keypoint_features(const AlignCloud& cloud,
                                                        const std::vector<int>& keypoints, double radius_m) {
  // The surface: points with a normal (a zero normal would enter the pair angles of its neighbours).
  std::vector<int> surface_of(cloud.size(), -1);
  auto surface = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.normals[i] == Eigen::Vector3f::Zero()) continue;
    surface_of[i] = static_cast<int>(surface->size());
    pcl::PointXYZ p;
    p.getVector3fMap() = cloud.points_m[i];
    surface->push_back(p);
    pcl::Normal n;
    n.getNormalVector3fMap() = cloud.normals[i];
    n.curvature = cloud.curvature[i];
    normals->push_back(n);
  }
  auto indices = pcl::make_shared<pcl::Indices>();
  for (int k : keypoints) indices->push_back(surface_of[static_cast<std::size_t>(k)]);
  pcl::FPFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> estimation;
  estimation.setInputCloud(surface);
  estimation.setInputNormals(normals);
  estimation.setIndices(indices);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setRadiusSearch(radius_m);
  pcl::PointCloud<pcl::FPFHSignature33> features;
  estimation.compute(features);
  return features;
}

bool finite_histogram(const pcl::FPFHSignature33& f) {
  return std::all_of(std::begin(f.histogram), std::end(f.histogram),
                     [](float v) { return std::isfinite(v); });
}

struct Pair {
  Eigen::Vector3d b, a;
  uint32_t b_keypoint = 0;
};

Eigen::Isometry3d yaw_pose(double yaw_rad, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// The yaw and translation minimising sum |a - (Rz(yaw) b + t)|^2 over the pairs (closed form: the centred
// horizontal cross and dot products give the yaw, the centroids the translation).
void fit_yaw_pose(const std::vector<const Pair*>& pairs, double& yaw_rad, Eigen::Vector3d& t) {
  Eigen::Vector3d mean_a = Eigen::Vector3d::Zero(), mean_b = Eigen::Vector3d::Zero();
  for (const Pair* p : pairs) {
    mean_a += p->a;
    mean_b += p->b;
  }
  mean_a /= static_cast<double>(pairs.size());
  mean_b /= static_cast<double>(pairs.size());
  double cross = 0, dot = 0;
  for (const Pair* p : pairs) {
    const Eigen::Vector3d a = p->a - mean_a, b = p->b - mean_b;
    cross += b.x() * a.y() - b.y() * a.x();
    dot += b.x() * a.x() + b.y() * a.y();
  }
  yaw_rad = std::atan2(cross, dot);
  t = mean_a - Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * mean_b;
}

struct Candidate {
  double yaw_rad = 0;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  uint32_t votes = 0;
};

}  // namespace

GlobalSearchResult GlobalSearch::search(const AlignCloud& a, const AlignCloud& b) const {
  if (!a.has_normals() || !b.has_normals())
    throw std::invalid_argument("GlobalSearch::search: both clouds need their normals (estimate_normals)");
  const GlobalSearchConfig& c = config_;
  GlobalSearchResult result;
  const std::vector<int> keys_a = select_keypoints(a, c.keypoint_min_curvature, c.max_keypoints);
  const std::vector<int> keys_b = select_keypoints(b, c.keypoint_min_curvature, c.max_keypoints);
  result.keypoints_a = keys_a.size();
  result.keypoints_b = keys_b.size();
  if (keys_a.size() < 3 || keys_b.size() < 3) return result;

  // Candidate pairs: each keypoint of B with its nearest keypoints of A in descriptor space.
  const pcl::PointCloud<pcl::FPFHSignature33> features_a = keypoint_features(a, keys_a, c.feature_radius_m);
  const pcl::PointCloud<pcl::FPFHSignature33> features_b = keypoint_features(b, keys_b, c.feature_radius_m);
  auto finite_a = pcl::make_shared<pcl::PointCloud<pcl::FPFHSignature33>>();
  std::vector<int> finite_a_key;
  for (std::size_t i = 0; i < features_a.size(); ++i) {
    if (!finite_histogram(features_a[i])) continue;
    finite_a->push_back(features_a[i]);
    finite_a_key.push_back(keys_a[i]);
  }
  if (finite_a->size() < 3) return result;
  pcl::KdTreeFLANN<pcl::FPFHSignature33> descriptor_tree;
  descriptor_tree.setInputCloud(finite_a);
  const int neighbours = std::min<int>(c.feature_neighbours, static_cast<int>(finite_a->size()));
  std::vector<Pair> pairs;
  pairs.reserve(keys_b.size() * static_cast<std::size_t>(neighbours));
  pcl::Indices nearest(static_cast<std::size_t>(neighbours));
  std::vector<float> distances(static_cast<std::size_t>(neighbours));
  for (std::size_t i = 0; i < features_b.size(); ++i) {
    if (!finite_histogram(features_b[i])) continue;
    if (descriptor_tree.nearestKSearch(features_b[i], neighbours, nearest, distances) <= 0) continue;
    for (int j : nearest) {
      pairs.push_back(
          Pair{b.points_m[static_cast<std::size_t>(keys_b[i])].cast<double>(),
               a.points_m[static_cast<std::size_t>(finite_a_key[static_cast<std::size_t>(j)])].cast<double>(),
               static_cast<uint32_t>(i)});
    }
  }
  result.pairs = pairs.size();
  if (pairs.empty()) return result;

  // The yaw sweep: each pair votes for a - Rz(yaw) b. Two grids, the second offset by half a cell, so that a
  // cluster on a cell boundary is whole in one of them.
  const double bin = c.translation_bin_m;
  const int yaw_steps = std::max(1, static_cast<int>(std::lround(360.0 / c.yaw_step_deg)));
  const int per_yaw = 3;  // best cells kept per grid and yaw
  std::vector<Candidate> candidates;
  geometry::VoxelGrid<uint32_t> grids[2];
  for (int s = 0; s < yaw_steps; ++s) {
    const double yaw = 2.0 * std::numbers::pi * s / yaw_steps;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int g = 0; g < 2; ++g) {
      geometry::VoxelGrid<uint32_t>& grid = grids[g];
      grid.clear();
      const double offset = 0.5 * g;
      for (const Pair& p : pairs) {
        const Eigen::Vector3d cell = (p.a - R * p.b) / bin + Eigen::Vector3d::Constant(offset);
        const geometry::VoxelKey key = geometry::voxel_key_of_scaled(cell);
        ++grid[grid.insert(key).first];
      }
      std::vector<Candidate> best;
      grid.for_each([&](uint32_t, const geometry::VoxelKey& key, uint32_t votes) {
        if (best.size() == per_yaw && votes <= best.back().votes) return;
        Candidate cand{yaw,
                       (Eigen::Vector3d(key.x, key.y, key.z) + Eigen::Vector3d::Constant(0.5 - offset)) * bin,
                       votes};
        best.insert(
            std::upper_bound(best.begin(), best.end(), cand,
                             [](const Candidate& x, const Candidate& y) { return x.votes > y.votes; }),
            cand);
        if (best.size() > per_yaw) best.pop_back();
      });
      candidates.insert(candidates.end(), best.begin(), best.end());
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.votes > y.votes; });

  // Two poses are one when they put B's keypoints (a sample of them) within hypothesis_separation_m of each
  // other, RMS: a yaw difference counts by how far it moves the points, not by its angle.
  std::vector<Eigen::Vector3f> sample;
  for (int key : keys_b) sample.push_back(b.points_m[static_cast<std::size_t>(key)]);
  const auto same_pose = [&](const Eigen::Isometry3d& x, const Eigen::Isometry3d& y) {
    return rms_displacement_m<Eigen::Vector3f>(sample, x, y, 200) < c.hypothesis_separation_m;
  };

  // The best-voted cells of distinct poses (a strong pose fills many neighbouring cells and yaws: without
  // this the runner-up would never be looked at), refined by consensus.
  const std::size_t refine_count = 4 * static_cast<std::size_t>(c.hypotheses);
  std::vector<Eigen::Isometry3d> seeds;
  for (const Candidate& cand : candidates) {
    const Eigen::Isometry3d T = yaw_pose(cand.yaw_rad, cand.t);
    if (std::any_of(seeds.begin(), seeds.end(), [&](const Eigen::Isometry3d& s) { return same_pose(T, s); }))
      continue;
    seeds.push_back(T);
    if (seeds.size() == refine_count) break;
  }
  std::vector<PoseHypothesis> refined;
  const double consensus_sq = c.consensus_distance_m * c.consensus_distance_m;
  std::vector<const Pair*> inliers;
  std::vector<uint8_t> keypoint_seen(keys_b.size());
  for (const Eigen::Isometry3d& seed : seeds) {
    double yaw = std::atan2(seed.linear()(1, 0), seed.linear()(0, 0));
    Eigen::Vector3d t = seed.translation();
    for (int round = 0; round < 3; ++round) {
      const Eigen::Isometry3d T = yaw_pose(yaw, t);
      inliers.clear();
      for (const Pair& p : pairs)
        if ((p.a - T * p.b).squaredNorm() <= consensus_sq) inliers.push_back(&p);
      if (inliers.size() < 3 || round == 2) break;
      fit_yaw_pose(inliers, yaw, t);
    }
    if (inliers.size() < 3) continue;
    std::fill(keypoint_seen.begin(), keypoint_seen.end(), 0);
    std::size_t distinct = 0;
    for (const Pair* p : inliers) {
      distinct += keypoint_seen[p->b_keypoint] ? 0 : 1;
      keypoint_seen[p->b_keypoint] = 1;
    }
    PoseHypothesis h;
    h.a_from_b = yaw_pose(yaw, t);
    h.yaw_deg = wrapped_deg(yaw * kDegPerRad);
    h.inlier_keypoints = distinct;
    h.inlier_pairs = inliers.size();
    refined.push_back(h);
  }
  std::stable_sort(refined.begin(), refined.end(), [](const PoseHypothesis& x, const PoseHypothesis& y) {
    return x.inlier_keypoints > y.inlier_keypoints;
  });
  for (const PoseHypothesis& h : refined) {
    if (std::any_of(result.hypotheses.begin(), result.hypotheses.end(),
                    [&](const PoseHypothesis& kept) { return same_pose(h.a_from_b, kept.a_from_b); }))
      continue;
    result.hypotheses.push_back(h);
    if (result.hypotheses.size() == static_cast<std::size_t>(c.hypotheses)) break;
  }
  return result;
}

}  // namespace thermolio::analyze::align
