thermolio_unit_test(test_lio_stage
  SOURCES
    TrajectoryTest.cpp
    LioStageTest.cpp
    LioMessagesTest.cpp
    LioConfigKeysTest.cpp
  LINK thermolio_daemon_core)
