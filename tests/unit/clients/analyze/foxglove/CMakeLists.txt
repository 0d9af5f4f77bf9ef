# thermolio-analyze foxglove's conversions against independent truth: transforms against Eigen's own
# composition of points, packed clouds against the codec's input within its precision, the map and path
# accumulators, and the converter on a recording written through recording::TopicChannels.
find_package(Eigen3 REQUIRED)
thermolio_unit_test(test_clients_analyze_foxglove
  SOURCES
    TransformsTest.cpp
    PointCloudPackingTest.cpp
    AccumulatorsTest.cpp
    FoxgloveConverterTest.cpp
  LINK thermolio_analyze_foxglove thermolio_common_recording thermolio_common_mcap Eigen3::Eigen)
