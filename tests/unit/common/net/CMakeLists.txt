# common/net: the UDP socket the Livox driver and emulator share (loopback only).
thermolio_unit_test(test_common_net SOURCES UdpSocketTest.cpp LINK thermolio_common_net)
