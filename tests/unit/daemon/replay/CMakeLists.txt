# The daemon's replay source (daemon/replay): a recording written here played back as it went in.
thermolio_unit_test(test_daemon_replay
  SOURCES ReplaySourceTest.cpp
  LINK thermolio_daemon_core thermolio_common_recording GTest::gmock)
