# common/geometry: the voxel grid against std::map under random inserts and erases, neighbour offsets, the
# downsampler against a brute-force voxel scan, point moments and both plane-fit solvers against Eigen.
thermolio_unit_test(test_common_geometry
  SOURCES
    PlaneFitTest.cpp
    PointMomentsTest.cpp
    VoxelDownsampleTest.cpp
    VoxelGridTest.cpp
    VoxelNeighboursTest.cpp
  LINK thermolio_common_geometry)
