# thermolio_sim_scene: scenes (YAML + OBJ/PLY meshes), Embree ray casting and the true temperature field
# T(x, t). Pure computation, no sockets, no threads of its own; queries are thread-safe.
find_package(Eigen3 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
thermolio_library(thermolio_sim_scene
  SOURCES
    SceneError.cpp
    DiurnalCurve.cpp
    SolarPosition.cpp
    SceneLoader.cpp
    TriangleMesh.cpp
    Scene.cpp
    RayCaster.cpp
    TemperatureField.cpp
  PUBLIC_LINK Eigen3::Eigen
  PRIVATE_LINK thermolio_common_config embree assimp::assimp)
# Shipped scenes are found by name from the source tree (THERMOLIO_SCENE_DIR in the environment overrides).
# The path goes to the one file that needs it: an absolute path in a define misses ccache in every new clone,
# so only this file recompiles there, not the library.
set_source_files_properties(SceneLoader.cpp PROPERTIES
  COMPILE_DEFINITIONS "THERMOLIO_SCENE_DIR=\"${THERMOLIO_SOURCE_DIR}/sim/scenes\"")
