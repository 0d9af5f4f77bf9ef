# The map side of the LIO (common/lio): the voxel map against brute force, plane fit against known planes,
# the voxel filter against an independent voxel count, and scan assembly from the simulator's own packets.
thermolio_unit_test(test_lio_map
  SOURCES
    DownsampleTest.cpp
    LioTypesTest.cpp
    PlaneFitTest.cpp
    ScanAssemblerTest.cpp
    VoxelMapTest.cpp
  LINK thermolio_common_lio thermolio_sim_livox)
