# The map side of the LIO (common/lio): the voxel map against brute force, plane fit against known planes and
# the voxel filter against an independent voxel count. (Scan assembly from Livox packets: tests/unit/livox_scan.)
thermolio_unit_test(test_lio_map
  SOURCES
    DownsampleTest.cpp
    PlaneFitTest.cpp
    VoxelMapTest.cpp
  LINK thermolio_common_lio)
