#pragma once
// The calibration procedures the daemon solves on the rig after a calib-capture (CaptureSolvers.hpp):
//   extrinsic  the capture's static scene -> common/calib's targetless LiDAR-thermal procedure from the
//              T_cam_lidar in force -> the rig with the new T_cam_lidar (proposed; calib-apply puts it in force)
// The intrinsic (a moving board) and radiometric (set points a person reads off the blackbody) procedures
// need what only the client knows, so thermolio-calib runs them on the capture's file instead.
#include "daemon/calib/CaptureSolvers.hpp"

namespace thermolio::daemon {

void register_procedure_solvers(CaptureSolvers& solvers);

}  // namespace thermolio::daemon
