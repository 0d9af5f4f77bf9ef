# The online refinement's pieces against constructed truth: the decision on solutions with known corrections
# and covariances, the LIO cloud window on scans with known poses (points moved into the frame at a stamp),
# the refiner's input checks and keyframe schedule. The end-to-end convergence on the simulator is
# tests/integration/test_calib_online.sh.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
thermolio_unit_test(test_common_calib_online
  SOURCES
    RefinementDecisionTest.cpp
    LioCloudWindowTest.cpp
    OnlineExtrinsicRefinerTest.cpp
    ${THERMOLIO_SOURCE_DIR}/tests/unit/common/calib/extrinsic/SyntheticEdgeScene.cpp
  LINK thermolio_common_calib_online thermolio_common_camera opencv_core opencv_imgproc
  SLOW OnlineExtrinsicRefiner.ARigOneDegreeOffIsCorrectedAndARightOneIsLeftAlone)
target_include_directories(test_common_calib_online SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
