thermolio_unit_test(test_common_recording
  SOURCES RawTopicsTest.cpp
  LINK thermolio_common_recording GTest::gmock)
