# thermolio_common_camera: pinhole + OpenCV distortion model (project, unproject, field-of-view factory).
# Pure Eigen; the unit tests compare it with OpenCV.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_common_camera
  SOURCES PinholeCamera.cpp
  PUBLIC_LINK Eigen3::Eigen)
