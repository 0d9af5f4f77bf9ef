# thermolio_common_lio: our LiDAR-inertial odometry (issue 4). It takes points with times (scans) and IMU samples
# in SI units; the Livox side (scan assembly from packets) is common/livox/scan. Map side: downsampling, plane
# fit and the incremental voxel map (on common/geometry); estimator side: the iterated Kalman filter.
# One source per line; each helper adds and removes only its own files.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_common_lio
  SOURCES
    ConstantVelocity.cpp
    Deskew.cpp
    Downsample.cpp
    Estimator.cpp
    ImuBuffer.cpp
    ImuIntegration.cpp
    ImuPropagation.cpp
    ImuWindow.cpp
    IteratedUpdate.cpp
    LioConfig.cpp
    LioPipeline.cpp
    LioState.cpp
    PlaneFit.cpp
    ScanAssemblerConfig.cpp
    StaticInitialiser.cpp
    StationaryDetector.cpp
    VoxelMap.cpp
  PUBLIC_LINK thermolio_common_config thermolio_common_geometry Eigen3::Eigen spdlog::spdlog)
