# Intrinsic calibration against independent truth: the simulator's true camera (the heated board rendered
# through it), OpenCV's own calibrateCamera on the same corners and OpenCV's published result on its real
# sample photographs (tests/data/checkerboard), closed forms for the model difference.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
thermolio_unit_test(test_common_calib_intrinsic
  SOURCES
    PreprocessingTest.cpp
    ModelDifferenceTest.cpp
    SimulatedCalibrationTest.cpp
    RealImagesTest.cpp
  LINK thermolio_common_calib_intrinsic thermolio_sim_calib_checkerboard
       opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d GTest::gmock
  # 18.6 s under AddressSanitizer: it renders and detects the whole simulated set of views.
  SLOW SimulatedIntrinsics.FullSetMeetsTheTargetsAndMatchesOpenCv)
target_include_directories(test_common_calib_intrinsic SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
