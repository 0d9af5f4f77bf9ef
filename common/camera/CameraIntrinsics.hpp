#pragma once
// Pinhole intrinsics with OpenCV's distortion model (k1, k2, p1, p2, k3): the camera model of the rig file,
// the simulator and the calibration suite. Pixel coordinates follow OpenCV: (0, 0) is the centre of the
// top-left pixel, u to the right, v down; the optical frame is z forward, x right, y down.
// Its keys (the rig file's camera.intrinsics, common/rig/README.md) are declared with the fields.
#include "common/config/Key.hpp"

namespace thermolio::camera {

struct CameraIntrinsics {
  int width_px = config::key(&width_px, "width_px", 640, {1, 100000}, "Image width, px", config::required);
  int height_px =
      config::key(&height_px, "height_px", 512, {1, 100000}, "Image height, px", config::required);
  double fx_px = config::key(&fx_px, "fx_px", 0.0, "Focal length along x, px", config::required);
  double fy_px = config::key(&fy_px, "fy_px", 0.0, "Focal length along y, px", config::required);
  double cx_px = config::key(&cx_px, "cx_px", 0.0, "Principal point x, px", config::required);
  double cy_px = config::key(&cy_px, "cy_px", 0.0, "Principal point y, px", config::required);
  // OpenCV order and meaning: radial k1, k2, k3; tangential p1, p2.
  double k1 = config::key(&k1, "k1", 0.0, "Radial distortion k1");
  double k2 = config::key(&k2, "k2", 0.0, "Radial distortion k2");
  double p1 = config::key(&p1, "p1", 0.0, "Tangential distortion p1");
  double p2 = config::key(&p2, "p2", 0.0, "Tangential distortion p2");
  double k3 = config::key(&k3, "k3", 0.0, "Radial distortion k3");
  bool operator==(const CameraIntrinsics&) const = default;
};

}  // namespace thermolio::camera
