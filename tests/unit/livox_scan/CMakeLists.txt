# The driver side of the LIO (common/livox/scan): scan assembly fed the simulator's own Livox packets and
# hand-built ones, and the IMU sample conversion.
thermolio_unit_test(test_livox_scan
  SOURCES
    ImuConversionTest.cpp
    ScanAssemblerTest.cpp
  LINK thermolio_common_livox_scan thermolio_sim_livox)
