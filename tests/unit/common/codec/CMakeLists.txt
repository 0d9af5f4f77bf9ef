thermolio_unit_test(test_common_codec
  SOURCES
    QuantisationTest.cpp
    ContainerTest.cpp
    RoundTripTest.cpp
    HostileInputTest.cpp
    VoxelStatisticsTest.cpp
  LINK thermolio_common_codec)
# VoxelStatisticsTest decodes the committed fuzz seeds, streams written before the voxel attributes existed
# (found through THERMOLIO_SOURCE_DIR, which ctest sets).
