#pragma once
// A static scene as the extrinsic calibration (paper §3.3) uses it: the LiDAR points accumulated while the
// rig stands still (the non-repetitive pattern fills in over ~15 s), in the LiDAR frame, and the thermal
// view of the same moment as a mean image (DN averaged over the frames, then converted to degC with the
// rig's radiometric model; noise falls by sqrt(frames)).
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace thermolio::calib {

struct StaticCapture {
  std::vector<Eigen::Vector3f> points_lidar_m;  // LiDAR frame
  std::vector<float> reflectivity;              // 0..255 as Livox reports it, one per point
  cv::Mat1f mean_dn;                            // height x width, DN averaged over `frames`
  cv::Mat1f temperature_c;                      // mean_dn through the rig's radiometric model
  std::size_t frames = 0;                       // thermal frames averaged
  double lidar_duration_s = 0;                  // span of the accumulated points
  std::int64_t start_ns = 0, end_ns = 0;        // capture window (host UTC ns)
  std::string source;                           // the recording or "sim", for messages and reports
};

}  // namespace thermolio::calib
