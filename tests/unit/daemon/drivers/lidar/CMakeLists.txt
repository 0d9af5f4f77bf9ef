# The Livox driver (daemon/drivers/lidar) against the SDK1 emulator over real UDP on 127.0.0.1 (ephemeral
# ports only, so parallel ctest runs do not collide): discovery, handshake, heartbeat timeout, recovery,
# byte-identical streams, every data type, time mapping, hostile datagrams; the driver against the stock
# Livox SDK's recorded session (tests/data/livox-sdk); plus the socket-free parts (gap
# counter, configs). (The emulator's own parts: tests/unit/sim/livox.)
thermolio_unit_test(test_daemon_drivers_lidar
  SOURCES
    BindRetryTest.cpp
    DiscoveryTest.cpp
    SdkConformanceTest.cpp
    StreamTest.cpp
    TimeMappingTest.cpp
    TimestampGapCounterTest.cpp
  LINK thermolio_sim_livox thermolio_daemon_lidar)
