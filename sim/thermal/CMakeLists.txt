# thermolio_sim_thermal: the simulated LWIR camera's optics and detector: per-pixel rays of the camera model,
# its true (non-rectangular) spectral response, and scene temperatures -> noisy DN frames. Pure computation,
# seeded and deterministic; no sockets, no threads (the GigE serving lives in sim/gige).
thermolio_library(thermolio_sim_thermal
  SOURCES
    MicrobolometerResponse.cpp
    PixelRays.cpp
    ThermalImager.cpp
  PUBLIC_LINK thermolio_common_camera thermolio_common_radiometry)
