#include "tests/bench/lio/PclVoxelGrid.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>

#include <pcl/filters/uniform_sampling.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace thermolio::lio::bench {

namespace {

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

template <typename Filter>
double time_filter(const std::vector<LidarPoint>& scan, int repetitions, std::size_t& out_points, Filter&& setup) {
  std::vector<double> t;
  std::vector<LidarPoint> out;
  for (int r = 0; r < repetitions; ++r) {
    const double t0 = cpu_ms();
    pcl::PointCloud<pcl::PointXYZI>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZI>);
    cloud->resize(scan.size());
    for (std::size_t i = 0; i < scan.size(); ++i) {
      auto& q = (*cloud)[i];
      q.x = scan[i].position_m.x();
      q.y = scan[i].position_m.y();
      q.z = scan[i].position_m.z();
      q.intensity = scan[i].intensity;
    }
    pcl::PointCloud<pcl::PointXYZI> filtered;
    setup(cloud, filtered);
    out.resize(filtered.size());
    for (std::size_t i = 0; i < filtered.size(); ++i)
      out[i] = LidarPoint{Eigen::Vector3f(filtered[i].x, filtered[i].y, filtered[i].z), filtered[i].intensity, 0};
    t.push_back(cpu_ms() - t0);
    out_points = filtered.size();
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

double pcl_voxel_grid_ms(const std::vector<LidarPoint>& scan, float leaf_m, int repetitions, std::size_t& out_points) {
  return time_filter(scan, repetitions, out_points, [&](const auto& cloud, auto& filtered) {
    pcl::VoxelGrid<pcl::PointXYZI> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(leaf_m, leaf_m, leaf_m);
    grid.filter(filtered);
  });
}

double pcl_uniform_sampling_ms(const std::vector<LidarPoint>& scan, float leaf_m, int repetitions,
                               std::size_t& out_points) {
  return time_filter(scan, repetitions, out_points, [&](const auto& cloud, auto& filtered) {
    pcl::UniformSampling<pcl::PointXYZI> sampling;
    sampling.setInputCloud(cloud);
    sampling.setRadiusSearch(leaf_m);
    sampling.filter(filtered);
  });
}

}  // namespace thermolio::lio::bench
