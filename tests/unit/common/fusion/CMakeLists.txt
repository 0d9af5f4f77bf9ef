# Fusion core (issue 5): pose interpolation against analytic motion, observation weights at their limits,
# surface normals of known planes, the fast projection against PinholeCamera, and FrameFusion against
# independently rendered frames (ray-plane / ray-box intersection per pixel): temperatures of a wall, no
# leak behind a pillar, with and without lens distortion.
thermolio_unit_test(test_common_fusion_core
  SOURCES
    PoseTrackTest.cpp
    ObservationWeightTest.cpp
    SurfaceNormalsTest.cpp
    FastProjectorTest.cpp
    FrameFusionTest.cpp
  LINK thermolio_common_fusion)

# The thermal voxel map, its file and its tiles' codec.
thermolio_unit_test(test_common_fusion_map
  SOURCES
    ThermalVoxelMapTest.cpp
    ThermalMapFileTest.cpp
    TileCodecTest.cpp
  LINK thermolio_common_fusion thermolio_common_codec)

# The fusion pipeline (common/fusion/FusionPipeline) driven deterministically: frames and scans in chosen
# orders and times against a wall whose temperature is analytic (frames rendered by ray casting through the
# rig's camera and radiometry): when each scan goes out, the camera-timeout paths (data time and wall time), a
# frame arriving late, a LIO re-initialisation (new map session), a calibration swap.
thermolio_unit_test(test_common_fusion_pipeline
  SOURCES
    FusionPipelineTest.cpp
  LINK thermolio_common_fusion thermolio_common_rig thermolio_sim_rig)
