# Emulated sensors: Livox scan pattern (FoV, rates, coverage) and IMU noise (Allan, bias walk, units).
thermolio_unit_test(test_sim_sensors
  SOURCES
    LivoxScanPatternTest.cpp
    ImuNoiseModelTest.cpp
  LINK thermolio_sim_sensors)
