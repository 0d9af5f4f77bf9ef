# thermolio_daemon_camera: the GigE Vision thermal camera driver (Aravis 0.8).
include(ThermolioAravis)

thermolio_library(thermolio_daemon_camera
  SOURCES AravisCameraConfig.cpp FrameIdTracker.cpp AravisCamera.cpp
  PUBLIC_LINK thermolio_common_status thermolio_common_livox thermolio_common_timesync Threads::Threads
  PRIVATE_LINK thermolio_aravis spdlog::spdlog)
