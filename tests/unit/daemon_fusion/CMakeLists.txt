thermolio_unit_test(test_daemon_fusion
  SOURCES
    FusionConfigKeysTest.cpp
    FusionStageTest.cpp
    TileScheduleTest.cpp
  LINK thermolio_daemon_core thermolio_sim_rig)
