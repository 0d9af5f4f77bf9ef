# thermolio-analyze merge's stages on synthetic voxels whose surfaces, views and weights are known by
# construction: the area of flat, tilted and thick surfaces, the area each view adds, the best view kept per
# patch with gaps filled from the others and view counts, the merged map's round trip through map.tlmap, and the
# persistence of anomalies across views.
thermolio_unit_test(test_clients_analyze_merge
  SOURCES
    SurfacePatchesTest.cpp
    ViewFusionTest.cpp
    MergedMapTest.cpp
    AnomalyPersistenceTest.cpp
    SessionMergerTest.cpp
  LINK thermolio_analyze_merge thermolio_common_fusion)
