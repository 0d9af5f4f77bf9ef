# The extrinsic solver against synthetic truth: oriented boxes with a temperature per face, a thermal image
# ray cast from a known T_cam_lidar through the distorted camera model, the LiDAR edges of the boxes. Thermal
# edges against lines drawn at known sub-pixel positions; the noise model against Monte Carlo; Jacobians
# against finite differences; the k-d tree against brute force; the solve from perturbed starts against
# the truth; refusals; the figures read back.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
thermolio_unit_test(test_common_calib_extrinsic
  SOURCES
    SyntheticEdgeScene.cpp
    LidarPointNoiseTest.cpp
    PointToLineResidualTest.cpp
    ThermalEdgesTest.cpp
    EdgeMatchingTest.cpp
    ExtrinsicSolverTest.cpp
    ExtrinsicFiguresTest.cpp
  LINK thermolio_common_calib_extrinsic thermolio_common_camera opencv_core opencv_imgproc opencv_imgcodecs
  SLOW ExtrinsicSolver.TwentyNoisyStartsMeetTheTarget)
target_include_directories(test_common_calib_extrinsic SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
