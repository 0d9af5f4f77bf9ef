# Simulator scenes: loading and validation, Embree ray casting against analytic geometry, the sun, shadows,
# defects and the ground-truth temperature query.
thermolio_unit_test(test_sim_scene
  SOURCES
    SceneTestFiles.cpp
    SceneLoaderTest.cpp
    RayCasterTest.cpp
    SunAndTemperatureTest.cpp
  LINK thermolio_sim_scene)
