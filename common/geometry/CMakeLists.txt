# thermolio_common_geometry: the geometry every area shares (issue 11): integer voxel keys and their hash, a
# voxel grid generic over what a voxel holds (the LIO map, the scan filter, the surface normals and the thermal
# map's tiles are all one), voxel downsampling, point moments and plane fitting. Eigen only, no PCL.
# One source per line; each helper adds and removes only its own files.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_common_geometry
  SOURCES
    PlaneFit.cpp
    PointMoments.cpp
    VoxelNeighbours.cpp
  PUBLIC_LINK Eigen3::Eigen)
