# thermolio_sim_calib_checkerboard: a heated checkerboard at varied poses, rendered per pixel through the
# simulator's TRUE camera model (distortion included) and sim::ThermalImager (noise): the input of the
# intrinsic calibration (paper §3.2b) with exact truth. Pure computation, seeded.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_sim_calib_checkerboard
  SOURCES
    HeatedCheckerboard.cpp
    CheckerboardPoses.cpp
  PUBLIC_LINK thermolio_sim_thermal thermolio_common_camera Eigen3::Eigen)
