# thermolio_common_calib_extrinsic: the targetless LiDAR-thermal extrinsic calibration of paper §3.3 —
# thermal edges (modified Canny), the k-d tree of edge pixels, edge matching (Eq. 5), the LiDAR point noise
# (Eq. 6-9), the point-to-line residual (Eq. 10-12), the optional coarse rotation search, the MLE solve on
# SE(3) (Eq. 13) and the Fig. 4 figures. OpenCV is public (cv::Mat in ThermalEdges.hpp).
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PCL 1.10 REQUIRED COMPONENTS common kdtree)
thermolio_library(thermolio_common_calib_extrinsic
  SOURCES
    ThermalEdges.cpp
    ThermalEdgeIndex.cpp
    LidarPointNoise.cpp
    EdgeMatching.cpp
    PointToLineResidual.cpp
    CoarseSearch.cpp
    ExtrinsicSolver.cpp
    ExtrinsicFigures.cpp
  PUBLIC_LINK thermolio_common_config thermolio_common_camera Eigen3::Eigen opencv_core
  PRIVATE_LINK thermolio_common_render thermolio_common_mapio thermolio_common_fusion thermolio_common_util opencv_imgproc
               opencv_imgcodecs ${PCL_LIBRARIES})
target_include_directories(thermolio_common_calib_extrinsic SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# PCL's headers only reach ThermalEdgeIndex.cpp; SYSTEM keeps their warnings out of -Werror.
target_include_directories(thermolio_common_calib_extrinsic SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
