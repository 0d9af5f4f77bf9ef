# The daemon's driver factory (daemon/sensors): which drivers a configuration starts.
thermolio_unit_test(test_daemon_sensors
  SOURCES DriverFactoryTest.cpp
  LINK thermolio_daemon_core GTest::gmock)
