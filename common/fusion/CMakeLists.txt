# thermolio_common_fusion: thermal-LiDAR fusion (issue 5): pose interpolation, per-frame projection with
# occlusion, observation weights, the thermal voxel map, its tiles and files, and the pipeline joining them
# (FusionPipeline: frames and scans in, painted clouds out; single-threaded, explicit times).
# One source per line; each helper adds and removes only its own files.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_common_fusion
  SOURCES
    FusionConfig.cpp
    ThermalVoxelMap.cpp
    ThermalMapFile.cpp
    TileCodec.cpp
    PoseTrack.cpp
    SurfaceNormals.cpp
    ObservationWeight.cpp
    FrameFusion.cpp
    FusionPipeline.cpp
  PUBLIC_LINK thermolio_common_geometry thermolio_common_lio thermolio_common_camera thermolio_common_radiometry thermolio_common_codec Eigen3::Eigen)
