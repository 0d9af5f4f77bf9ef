# The daemon's command verbs (daemon/commands): the dispatcher, and the server answering over in-process DDS.
thermolio_unit_test(test_daemon_commands
  SOURCES
    CommandDispatcherTest.cpp
    CommandServerTest.cpp
    ${THERMOLIO_SOURCE_DIR}/tests/unit/common/dds/LoopbackDomain.cpp
  LINK thermolio_daemon_core GTest::gmock)
