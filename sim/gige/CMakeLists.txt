# thermolio_sim_gige: the simulated thermal camera served as a GigE Vision device (Aravis's ArvGvFakeCamera).

include(ThermolioAravis)

thermolio_library(thermolio_sim_gige
  SOURCES DeviceClock.cpp GigECameraServer.cpp
  PUBLIC_LINK thermolio_common_config
  PRIVATE_LINK thermolio_aravis spdlog::spdlog)
