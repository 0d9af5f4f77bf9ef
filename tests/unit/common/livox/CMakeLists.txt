# Livox SDK1 wire protocol: CRCs, command frames, typed messages, data packets, hostile input.
thermolio_unit_test(test_common_livox
  SOURCES
    CommandFrameTest.cpp
    CommandsTest.cpp
    CrcTest.cpp
    DataPacketTest.cpp
    RobustnessTest.cpp
  LINK thermolio_common_livox)
