# thermolio-daemon: drivers, pipeline threads, publishers, commands, health.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/drivers/camera/CMakeLists.txt)
  add_subdirectory(drivers/camera)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/drivers/lidar/CMakeLists.txt)
  add_subdirectory(drivers/lidar)
endif()
add_subdirectory(drivers/imu)
thermolio_library(thermolio_daemon_core
  SOURCES DaemonConfig.cpp Daemon.cpp
          health/ProcessStats.cpp health/HealthPublisher.cpp
          commands/CommandDispatcher.cpp commands/CommandServer.cpp
          system/Systemd.cpp
          sensors/SensorHub.cpp sensors/RawPublisher.cpp sensors/DriverFactory.cpp
          replay/ReplaySource.cpp pipeline/StageWorker.cpp
          lio/TrajectoryRecorder.cpp lio/LioStatsFile.cpp lio/LioMessages.cpp lio/LioStage.cpp lio/LioPublisher.cpp
          lio/RecordedLidarModel.cpp
          fusion/FusionStage.cpp fusion/FusedCloudPublisher.cpp fusion/MapTilePublisher.cpp
          analysis/AnomalyPublisher.cpp
          preview/ThermalPreviewPublisher.cpp
          calib/RigCompatibility.cpp calib/CalibrationStore.cpp calib/CalibrationPublisher.cpp calib/CaptureSolvers.cpp
          calib/RawCapture.cpp calib/CalibrationService.cpp calib/RecordedCamera.cpp calib/OnlineRefinementStage.cpp
  PUBLIC_LINK thermolio_daemon_lidar thermolio_daemon_imu thermolio_daemon_camera
              thermolio_common_lio thermolio_common_fusion thermolio_common_anomaly thermolio_common_preview thermolio_common_mapio thermolio_common_codec thermolio_common_rig
              thermolio_common_dds thermolio_common_livox thermolio_common_livox_scan thermolio_common_mcap thermolio_common_recording thermolio_common_config thermolio_common_status thermolio_common_util
              thermolio_common_session thermolio_common_calib_online
              nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE_LINK PkgConfig::SYSTEMD)

# The procedures solved on the rig after a calib-capture (PCL, OpenCV): only the program links them, so the
# daemon's unit tests stay light.
thermolio_library(thermolio_daemon_calib_solvers
  SOURCES calib/ProcedureSolvers.cpp
  PUBLIC_LINK thermolio_daemon_core
  PRIVATE_LINK thermolio_common_calib_procedures thermolio_common_calib_recording_io)

thermolio_program(thermolio-daemon SOURCES main.cpp LINK thermolio_daemon_core thermolio_daemon_calib_solvers CLI11::CLI11 yaml-cpp)
