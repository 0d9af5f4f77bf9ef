# LiDAR edges against known geometry: a scan ray cast (sim RayCaster) from a scene of boxes whose every
# edge is known in closed form; depth discontinuities (a box hanging in front of a wall) must give no edge;
# curved or unstructured scans must give the "no planes" verdict.
thermolio_unit_test(test_common_calib_lidar_edges
  SOURCES LidarEdgeExtractorTest.cpp
  LINK thermolio_common_calib_lidar_edges thermolio_sim_scene)
