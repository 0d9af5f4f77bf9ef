thermolio_unit_test(test_daemon_lio
  SOURCES
    TrajectoryRecorderTest.cpp
    LioStageTest.cpp
    LioMessagesTest.cpp
    LioConfigKeysTest.cpp
  LINK thermolio_daemon_core)
