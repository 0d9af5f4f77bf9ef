# thermolio_common_anomaly: thermal anomalies on the model's surfaces (issue 13 §5): surface patches (a plane
# per cell), each surface's robust background, and the clusters warmer or colder than it, measured and
# classified, incrementally as the map grows. Eigen and common/geometry only (and fusion::VoxelRecord, a plain
# struct, for the one conversion from the map's records): the daemon runs it live, thermolio-analyze offline.
find_package(Eigen3 REQUIRED)
thermolio_library(thermolio_common_anomaly
  SOURCES
    SurfacePatches.cpp
    SurfaceBackground.cpp
    AnomalyMeasure.cpp
    AnomalyDetector.cpp
    AnomalyTracker.cpp
  PUBLIC_LINK thermolio_common_geometry thermolio_common_config Eigen3::Eigen)
