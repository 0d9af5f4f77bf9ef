#pragma once
// Pinhole intrinsics with OpenCV's distortion model (k1, k2, p1, p2, k3): the camera model of the rig file,
// the simulator and the calibration suite. Pixel coordinates follow OpenCV: (0, 0) is the centre of the
// top-left pixel, u to the right, v down; the optical frame is z forward, x right, y down.
namespace thermolio::camera {

struct CameraIntrinsics {
  int width_px = 640;
  int height_px = 512;
  double fx_px = 0;
  double fy_px = 0;
  double cx_px = 0;
  double cy_px = 0;
  // OpenCV order and meaning: radial k1, k2, k3; tangential p1, p2.
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool operator==(const CameraIntrinsics&) const = default;
};

}  // namespace thermolio::camera
