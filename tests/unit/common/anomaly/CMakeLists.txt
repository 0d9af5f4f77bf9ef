# Anomaly detection on synthetic surfaces with known defects: a wall with a cold patch, a warm patch, a crack
# and a sharp-edged "window", meeting a floor.
thermolio_unit_test(test_common_anomaly
  SOURCES AnomalyDetectorTest.cpp
  LINK thermolio_common_anomaly)
thermolio_unit_test(test_common_anomaly_tracker
  SOURCES AnomalyTrackerTest.cpp
  LINK thermolio_common_anomaly)
# The incremental detector equals a full examination after every step of a growing, changing map.
thermolio_unit_test(test_common_anomaly_incremental
  SOURCES IncrementalAnomalyDetectorTest.cpp
  LINK thermolio_common_anomaly)
