thermolio_unit_test(test_daemon
  SOURCES
    DaemonConfigTest.cpp
    DriverFactoryTest.cpp
    CommandDispatcherTest.cpp
    ProcessStatsTest.cpp
    CommandServerTest.cpp
    ReplaySourceTest.cpp
    ${THERMOLIO_SOURCE_DIR}/tests/unit/dds/LoopbackDomain.cpp
  LINK thermolio_daemon_core thermolio_common_recording GTest::gmock)
