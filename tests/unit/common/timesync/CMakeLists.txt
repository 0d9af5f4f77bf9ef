thermolio_unit_test(test_common_timesync
  SOURCES
    LowerEnvelopeFitTest.cpp
    ClockSyncAccuracyTest.cpp
    ClockSyncEventsTest.cpp
  LINK thermolio_common_timesync)
