# thermolio_common_calib_online: the online refinement of T_cam_lidar (issue 14 §5) - the offline targetless
# solver (extrinsic, lidar_edges, procedures) fed with views gathered on the move from the LIO's scans and
# poses (lio, fusion's PoseTrack). Pure: no thread, no clock, no DDS.
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_library(thermolio_common_calib_online
  SOURCES
    OnlineRefinementConfig.cpp
    LioCloudWindow.cpp
    RefinementDecision.cpp
    OnlineExtrinsicRefiner.cpp
  PUBLIC_LINK thermolio_common_calib_extrinsic thermolio_common_calib_lidar_edges thermolio_common_lio
              thermolio_common_fusion thermolio_common_config thermolio_common_camera Eigen3::Eigen opencv_core
  PRIVATE_LINK thermolio_common_calib_procedures thermolio_common_util spdlog::spdlog)
