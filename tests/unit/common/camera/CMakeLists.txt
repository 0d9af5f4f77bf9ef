# Pinhole camera with OpenCV distortion, checked against OpenCV itself (projectPoints, undistortPoints).
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
thermolio_unit_test(test_common_camera
  SOURCES PinholeCameraTest.cpp
  LINK thermolio_common_camera opencv_core opencv_calib3d)
target_include_directories(test_common_camera SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
