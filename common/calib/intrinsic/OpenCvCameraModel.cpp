#include "common/calib/intrinsic/OpenCvCameraModel.hpp"

#include <stdexcept>
#include <string>

namespace thermolio::calib {

cv::Mat camera_matrix(const camera::CameraIntrinsics& c) {
  return (cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
}

cv::Mat distortion_vector(const camera::CameraIntrinsics& c) {
  return (cv::Mat_<double>(1, 5) << c.k1, c.k2, c.p1, c.p2, c.k3);
}

camera::CameraIntrinsics intrinsics_from_opencv(const cv::Mat& camera_matrix, const cv::Mat& distortion,
                                                cv::Size image_size) {
  if (camera_matrix.rows != 3 || camera_matrix.cols != 3) {
    throw std::invalid_argument("intrinsics_from_opencv: the camera matrix is " +
                                std::to_string(camera_matrix.rows) + " x " +
                                std::to_string(camera_matrix.cols) + ", expected 3 x 3");
  }
  cv::Mat k, d;
  camera_matrix.convertTo(k, CV_64F);
  distortion.reshape(1, 1).convertTo(d, CV_64F);
  if (d.cols < 5) {
    throw std::invalid_argument("intrinsics_from_opencv: " + std::to_string(d.cols) +
                                " distortion coefficients, expected 5 (k1 k2 p1 p2 k3)");
  }
  for (int i = 5; i < d.cols; ++i) {
    if (d.at<double>(0, i) != 0.0) {
      throw std::invalid_argument("intrinsics_from_opencv: distortion coefficient " + std::to_string(i) +
                                  " is not zero: the rig's model has k1 k2 p1 p2 k3 only");
    }
  }
  camera::CameraIntrinsics c;
  c.width_px = image_size.width;
  c.height_px = image_size.height;
  c.fx_px = k.at<double>(0, 0);
  c.fy_px = k.at<double>(1, 1);
  c.cx_px = k.at<double>(0, 2);
  c.cy_px = k.at<double>(1, 2);
  c.k1 = d.at<double>(0, 0);
  c.k2 = d.at<double>(0, 1);
  c.p1 = d.at<double>(0, 2);
  c.p2 = d.at<double>(0, 3);
  c.k3 = d.at<double>(0, 4);
  return c;
}

}  // namespace thermolio::calib
