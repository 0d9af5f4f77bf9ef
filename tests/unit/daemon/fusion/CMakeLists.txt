# The daemon's fusion stage (daemon/fusion): its config keys, the stage against an analytic wall, a
# calibration handed over while it runs (calib-apply), the tile schedule.
thermolio_unit_test(test_daemon_fusion
  SOURCES
    FusionConfigKeysTest.cpp
    FusionStageTest.cpp
    FusionCalibrationTest.cpp
    TileScheduleTest.cpp
    ${THERMOLIO_SOURCE_DIR}/tests/unit/common/dds/LoopbackDomain.cpp
  LINK thermolio_daemon_core thermolio_sim_rig)
