# The simulated thermal camera: DN against the quadrature truth, NETD, emissivity, FPN and drift, seeded
# replay, the true response against the calibration's rectangular band, and the per-pixel rays.
thermolio_unit_test(test_sim_thermal
  SOURCES
    ThermalImagerTest.cpp
    FastGaussianTest.cpp
    TrueResponseTest.cpp
    PixelRaysTest.cpp
  LINK thermolio_sim_thermal)
