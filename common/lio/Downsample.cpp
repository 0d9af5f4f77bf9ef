#include "common/lio/Downsample.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "common/geometry/VoxelDownsample.hpp"

// Why not PCL (the brief asks for PCL where it fits): measured by tests/bench/lio/bench_voxel_map on this
// (shared, loaded) host, one core, CPU time, a 24 000-point Avia-like scan, PCL with the copies in and out:
//   leaf 0.5 m: this hash 0.29-0.46 ms, pcl::VoxelGrid 0.50-0.71 ms, pcl::UniformSampling 1.17 ms
//   leaf 0.2 m: this hash 0.33-0.64 ms, pcl::VoxelGrid 0.81-1.08 ms, pcl::UniformSampling 1.57 ms
// PCL fits the 10 ms budget, but VoxelGrid returns centroids, which have no stamp, and deskewing needs each
// point's own time; UniformSampling keeps a real point (the nearest the centre, as here) but returns no index
// to find its stamp by, and is 3-4x slower. So a real point per voxel from common/geometry's voxel grid.
namespace thermolio::lio {

void voxel_downsample(const std::vector<LidarPoint>& in, float leaf_m, std::vector<LidarPoint>& out) {
  if (&in == &out) throw std::invalid_argument("voxel_downsample: in and out are the same vector");
  if (!std::isfinite(leaf_m)) {
    std::ostringstream s;
    s << "voxel_downsample: leaf_m = " << leaf_m << " is not finite";
    throw std::invalid_argument(s.str());
  }
  out.clear();
  if (leaf_m <= 0) {
    out = in;
    return;
  }
  // Scratch reused across the calls of a thread: no allocation per scan once warm.
  thread_local geometry::VoxelDownsampler filter;
  thread_local std::vector<uint32_t> kept;
  filter.select(
      in.size(), leaf_m, [&](std::size_t i) -> const Eigen::Vector3f& { return in[i].position_m; }, kept);
  out.reserve(kept.size());
  for (const uint32_t i : kept) out.push_back(in[i]);
}

}  // namespace thermolio::lio
