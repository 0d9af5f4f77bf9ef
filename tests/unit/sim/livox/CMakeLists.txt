# The Livox SDK1 emulator (sim/livox): the packet maker against analytic sources; the emulator answering the
# stock Livox SDK's recorded frames (tests/data/livox-sdk); and the emulator's
# simulated packet loss (thermolio-sim --live --lidar-packet-loss) seen by the real driver over loopback UDP
# (tests/unit/daemon/drivers/lidar/LinkTestSupport), an executable of its own as before.
thermolio_unit_test(test_sim_livox SOURCES PacketMakerTest.cpp SdkConformanceTest.cpp LINK thermolio_sim_livox)
thermolio_unit_test(test_sim_livox_packet_loss SOURCES PacketLossTest.cpp LINK thermolio_sim_livox thermolio_daemon_lidar)
