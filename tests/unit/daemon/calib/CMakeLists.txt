# The daemon's calibration store, publisher, raw capture and calib-* verbs (daemon/calib/).
thermolio_unit_test(test_daemon_calib
  SOURCES
    CalibrationStoreTest.cpp
    CalibrationServiceTest.cpp
    RawCaptureTest.cpp
    ${THERMOLIO_SOURCE_DIR}/tests/unit/common/dds/LoopbackDomain.cpp
  LINK thermolio_daemon_core thermolio_common_recording thermolio_sim_rig)
