# thermolio_sim_calib_blackbody: the simulated radiometric calibration bench: an extended blackbody at
# commanded set temperatures with a first-order settling transient, rendered through sim::ThermalImager.
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_library(thermolio_sim_calib_blackbody
  SOURCES BlackbodyRig.cpp
  PUBLIC_LINK thermolio_sim_thermal opencv_core)
target_include_directories(thermolio_sim_calib_blackbody SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
