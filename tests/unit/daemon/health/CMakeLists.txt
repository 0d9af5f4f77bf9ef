# The daemon's process statistics (daemon/health/ProcessStats).
thermolio_unit_test(test_daemon_health
  SOURCES ProcessStatsTest.cpp
  LINK thermolio_daemon_core)
