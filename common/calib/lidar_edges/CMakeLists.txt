# thermolio_common_calib_lidar_edges: depth-continuous edges of a static LiDAR scan from intersections of
# fitted planes (paper §3.3 a). PCL (octree voxels, normals, region growing) in the .cpp files only.
find_package(Eigen3 REQUIRED)
find_package(PCL 1.10 REQUIRED COMPONENTS common octree kdtree search features segmentation)
thermolio_library(thermolio_common_calib_lidar_edges
  SOURCES
    LidarEdgeConfig.cpp
    BeamCells.cpp
    PlaneFit.cpp
    PlaneIntersection.cpp
    LidarEdgeExtractor.cpp
  PUBLIC_LINK thermolio_common_config Eigen3::Eigen
  PRIVATE_LINK thermolio_common_geometry ${PCL_LIBRARIES})
# PCL's headers only reach the .cpp files; SYSTEM keeps their warnings out of -Werror.
target_include_directories(thermolio_common_calib_lidar_edges SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(thermolio_common_calib_lidar_edges PRIVATE ${PCL_DEFINITIONS})
