# thermolio_common_lio: our LiDAR-inertial odometry (issue 4). Map side: scan assembly from Livox packets,
# downsampling, plane fit and the incremental voxel map; estimator side: the iterated Kalman filter.
# One source per line; each helper adds and removes only its own files.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_common_lio
  SOURCES
    Deskew.cpp
    Downsample.cpp
    Estimator.cpp
    ImuBuffer.cpp
    ImuIntegration.cpp
    ImuPropagation.cpp
    ImuWindow.cpp
    IteratedUpdate.cpp
    LioConfig.cpp
    LioState.cpp
    LioTypes.cpp
    PlaneFit.cpp
    ScanAssembler.cpp
    StaticInitialiser.cpp
    StationaryDetector.cpp
    VoxelMap.cpp
  PUBLIC_LINK thermolio_common_config thermolio_common_livox Eigen3::Eigen spdlog::spdlog)
