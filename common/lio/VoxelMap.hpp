#pragma once
// iVox-like incremental voxel hash map in the world frame (the model is Faster-LIO's iVox, Bai et al. 2022):
// points are binned into cubic voxels found through a hash of the integer voxel coordinates; each voxel
// holds a small bounded list of points. A k-nearest query looks only at the query's voxel and its 6 face
// (7), 18 face+edge (19) or 26 (27) neighbours, so it costs O(neighbourhood × points per voxel) whatever
// the map size. Unlike a k-d tree nothing is ever rebuilt.
//
// Memory is bounded twice: a voxel takes at most max_points_per_voxel points, no two closer than
// min_point_spacing_m, and recentre() drops the voxels whose centre is farther than window_radius_m from the
// rig, so on an hour-long run the map holds only the neighbourhood of the rig.
//
// Layout (why it is fast): common/geometry's VoxelGrid (open addressing, 16-byte entries, load <= 1/2) maps a
// voxel's coordinates to a stable index; index s owns one fixed block of a flat float array holding its point
// count and then up to max_points_per_voxel points, so the count arrives in the same cache line as the first
// point. A query first resolves all its cells and prefetches their blocks, so the (cache-missing) memory
// reads of the 7..27 cells overlap instead of following one another; it allocates nothing.
// nearest() is const and keeps no scratch state: any number of threads may query concurrently (but not
// while another inserts or recentres).
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/config/Key.hpp"
#include "common/geometry/VoxelGrid.hpp"
#include "common/geometry/VoxelKey.hpp"

namespace thermolio::lio {

struct VoxelMapConfig {
  // hash cell size (Faster-LIO's default resolution)
  double voxel_size_m = config::key(&voxel_size_m, "voxel_size_m", 0.5, {0.01, 100.0},
                                    "Cell size of the voxel-hash map, metres");
  int max_points_per_voxel =
      config::key(&max_points_per_voxel, "max_points_per_voxel", 20, {1, 256},
                  "Map points a voxel holds at most (bounded density; each voxel reserves 12 B per point)");
  double min_point_spacing_m = config::key(
      &min_point_spacing_m, "min_point_spacing_m", 0.1, {0.0, 100.0},
      "A new point closer than this (m) to one already in its voxel is not added; at most voxel_size_m");
  double window_radius_m = config::key(
      &window_radius_m, "window_radius_m", 100, {config::positive, 1e6},
      "Voxels farther than this (m) from the rig are dropped: the local map follows the rig (memory bound)");
  int search_neighbourhood =
      config::key(&search_neighbourhood, "search_neighbourhood", 7,
                  {"1, 7, 19 or 27", [](const int& n) { return n == 1 || n == 7 || n == 19 || n == 27; }},
                  "Voxels searched for nearest neighbours: 1 (own), 7 (faces), 19 (edges) or 27 (all)");
  // recentre() sweeps the map (O(voxels)) only once the rig has moved this far since the last sweep, so
  // the window edge is at most this much late; 0 sweeps on every call.
  double recentre_min_travel_m = config::key(
      &recentre_min_travel_m, "recentre_min_travel_m", 1.0, {0.0, 1e6},
      "The map window is swept once the rig moved this far (m) since the last sweep; 0: every scan");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key> and its value.
  void validate(const std::string& where) const;
};

class VoxelMap {
 public:
  static constexpr std::size_t kMaxNeighbours = 64;  // largest k nearest() accepts

  // Throws std::invalid_argument for a config validate() refuses.
  explicit VoxelMap(VoxelMapConfig config);

  // Adds the points (world frame) subject to the density bound and spacing; once recentre() has been called,
  // points outside the window are not added either. Non-finite points are ignored.
  void insert(std::span<const Eigen::Vector3f> world_points);

  // Up to k nearest map points to q within max_distance_m (among the searched neighbourhood), nearest
  // first; out is overwritten (its capacity reused); returns how many. Throws std::invalid_argument for
  // k > kMaxNeighbours. A non-finite q finds nothing.
  std::size_t nearest(const Eigen::Vector3f& q, std::size_t k, float max_distance_m,
                      std::vector<Eigen::Vector3f>& out) const;
  // The same, also giving the squared distances (same order) for callers that weight by them.
  std::size_t nearest(const Eigen::Vector3f& q, std::size_t k, float max_distance_m,
                      std::vector<Eigen::Vector3f>& out, std::vector<float>& distance_sq_m2) const;

  // Sets the window centre and drops voxels outside it (see recentre_min_travel_m).
  void recentre(const Eigen::Vector3d& rig_position_m);

  std::size_t point_count() const { return point_count_; }
  std::size_t voxel_count() const { return grid_.size(); }
  // Every map point (in no particular order), for tests, diagnostics and saving the map; overwrites out.
  void copy_points(std::vector<Eigen::Vector3f>& out) const;
  // Bytes held by the table and the point storage (for memory reports).
  std::size_t memory_bytes() const;
  void clear();

  const VoxelMapConfig& config() const { return config_; }
  // The integer coordinates of the voxel holding p: floor(p / voxel_size_m).
  std::array<int32_t, 3> voxel_of(const Eigen::Vector3f& p) const;

 private:
  using Grid = geometry::VoxelGrid<geometry::NoContents>;  // a voxel's points live in blocks_ by its index

  void drop_voxel(uint32_t index);
  // Block of voxel index s: [count (uint32 bits), x0, y0, z0, x1, ...].
  float* block(uint32_t index) { return blocks_.data() + static_cast<std::size_t>(index) * block_floats_; }
  const float* block(uint32_t index) const {
    return blocks_.data() + static_cast<std::size_t>(index) * block_floats_;
  }
  static uint32_t block_count(const float* b);
  static void set_block_count(float* b, uint32_t count);

  template <typename Emit>
  std::size_t search(const Eigen::Vector3f& q, std::size_t k, float max_distance_m, Emit emit) const;

  VoxelMapConfig config_;
  float inv_voxel_size_;
  float min_spacing_sq_;
  std::size_t capacity_;      // points per voxel
  std::size_t block_floats_;  // 1 + 3 * capacity_, rounded up to 16 bytes
  std::vector<geometry::VoxelKey> offsets_;

  Grid grid_;
  std::vector<float> blocks_;  // by voxel index, block_floats_ each

  std::size_t point_count_ = 0;
  bool has_centre_ = false;
  Eigen::Vector3d centre_m_{0, 0, 0};
  Eigen::Vector3d last_sweep_m_{0, 0, 0};
};

}  // namespace thermolio::lio
