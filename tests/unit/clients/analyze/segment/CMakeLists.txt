# thermolio-analyze segment's algorithm on small synthetic voxel maps whose classes are known by
# construction: a floor, a wall with a colder rectangle, a flight of steps, a 1:12 slope.
thermolio_unit_test(test_clients_analyze_segment
  SOURCES SurfaceSegmenterTest.cpp
  LINK thermolio_analyze_segment)
