# thermolio_common_calib_intrinsic: the thermal camera's geometric calibration (paper §3.2b) from heated-
# checkerboard views: thermal preprocessing, OpenCV chessboard detection with sub-pixel refinement, Zhang +
# nonlinear refinement (cv::calibrateCamera, k1 k2 p1 p2 k3) with bad-view rejection, the image coverage map
# and the difference between two camera models over the whole image. OpenCV types appear in the headers
# (corner lists, images), so its include directories are public.
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
thermolio_library(thermolio_common_calib_intrinsic
  SOURCES
    ChessboardGeometry.cpp
    ThermalPreprocessing.cpp
    ChessboardDetector.cpp
    OpenCvCameraModel.cpp
    IntrinsicCalibrator.cpp
    ModelDifference.cpp
    CoverageMap.cpp
    IntrinsicReport.cpp
  PUBLIC_LINK thermolio_common_config thermolio_common_camera Eigen3::Eigen nlohmann_json::nlohmann_json opencv_core opencv_imgproc
              opencv_calib3d)
target_include_directories(thermolio_common_calib_intrinsic SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
