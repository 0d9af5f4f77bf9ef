#pragma once
// CameraIntrinsics <-> OpenCV's camera matrix and distortion vector (k1, k2, p1, p2, k3), both CV_64F.
#include <opencv2/core/mat.hpp>

#include "common/camera/CameraIntrinsics.hpp"

namespace thermolio::calib {

cv::Mat camera_matrix(const camera::CameraIntrinsics& intrinsics);      // 3 x 3
cv::Mat distortion_vector(const camera::CameraIntrinsics& intrinsics);  // 1 x 5
// Throws std::invalid_argument when K is not 3 x 3 or the distortion has fewer than 5 coefficients
// (more are accepted only when they are zero: the rig's model has five).
camera::CameraIntrinsics intrinsics_from_opencv(const cv::Mat& camera_matrix, const cv::Mat& distortion,
                                                cv::Size image_size);

}  // namespace thermolio::calib
