# Fusion core (issue 5): pose interpolation against analytic motion, observation weights at their limits,
# surface normals of known planes, the fast projection against PinholeCamera, and FrameFusion against
# independently rendered frames (ray-plane / ray-box intersection per pixel): temperatures of a wall, no
# leak behind a pillar, with and without lens distortion.
thermolio_unit_test(test_fusion_core
  SOURCES
    PoseTrackTest.cpp
    ObservationWeightTest.cpp
    SurfaceNormalsTest.cpp
    FastProjectorTest.cpp
    FrameFusionTest.cpp
  LINK thermolio_common_fusion)
