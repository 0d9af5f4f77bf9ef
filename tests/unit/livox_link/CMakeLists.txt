# Livox SDK1 emulator <-> driver over real UDP on 127.0.0.1 (ephemeral ports only, so parallel ctest runs do
# not collide): discovery, handshake, heartbeat timeout, recovery, byte-identical streams, every data type,
# time mapping, hostile datagrams; plus the socket-free parts (packet maker, gap counter, configs).
thermolio_unit_test(test_livox_link
  SOURCES
    BindRetryTest.cpp
    DiscoveryTest.cpp
    PacketMakerTest.cpp
    StreamTest.cpp
    TimeMappingTest.cpp
    TimestampGapCounterTest.cpp
  LINK thermolio_sim_livox thermolio_daemon_lidar)
# The emulator's simulated packet loss (thermolio-sim --live --lidar-packet-loss) seen by the real driver.
thermolio_unit_test(test_livox_link_loss SOURCES PacketLossTest.cpp LINK thermolio_sim_livox thermolio_daemon_lidar)
