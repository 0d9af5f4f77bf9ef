# Livox SDK1 wire protocol: CRCs, command frames, typed messages, data packets, hostile input, and the stock
# Livox SDK's own recorded bytes (tests/data/livox-sdk).
thermolio_unit_test(test_common_livox
  SOURCES
    CommandFrameTest.cpp
    CommandsTest.cpp
    CrcTest.cpp
    DataPacketTest.cpp
    RobustnessTest.cpp
    SdkTranscriptTest.cpp
  LINK thermolio_common_livox)
