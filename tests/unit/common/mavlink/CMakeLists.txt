# MAVLink framing and messages against node-mavlink's bytes (tests/data/mavlink), round trips, hostile input.
thermolio_unit_test(test_common_mavlink SOURCES MavlinkCodecTest.cpp LINK thermolio_common_mavlink)
