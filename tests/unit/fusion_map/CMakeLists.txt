thermolio_unit_test(test_fusion_map
  SOURCES
    ThermalVoxelMapTest.cpp
    ThermalMapFileTest.cpp
    TileCodecTest.cpp
  LINK thermolio_common_fusion thermolio_common_codec)
