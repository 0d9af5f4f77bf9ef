# The driver side of the LIO (common/livox/scan): scan assembly fed the simulator's own Livox packets and
# hand-built ones, the IMU sample conversion, and the Livox LIO pipeline (LivoxLioPipeline): the scan
# assembly starts over at a re-initialisation.
thermolio_unit_test(test_common_livox_scan
  SOURCES
    ImuConversionTest.cpp
    ScanAssemblerTest.cpp
    LivoxLioPipelineTest.cpp
  LINK thermolio_common_livox_scan thermolio_common_lio thermolio_sim_livox)
