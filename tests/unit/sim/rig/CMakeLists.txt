# sim/rig: the paper's rig the simulator starts from (against Table 1 and OpenCV's projection) and the true
# device clocks of a truth folder (clocks.yaml).
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
thermolio_unit_test(test_sim_rig
  SOURCES
    DefaultRigTest.cpp
    DeviceClockTruthTest.cpp
  LINK thermolio_sim_rig opencv_core opencv_calib3d)
target_include_directories(test_sim_rig SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
