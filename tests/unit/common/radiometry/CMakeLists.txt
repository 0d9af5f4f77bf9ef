# Radiometry against analytic truth: Planck values, Wien's peak, Stefan-Boltzmann, the series form of the
# band integral; the look-up table and its inverse; DN <-> temperature with emissivity correction, for a
# pixel and a whole frame; the K/B fit against OpenCV's least-squares solve.
find_package(OpenCV REQUIRED COMPONENTS core)
thermolio_unit_test(test_common_radiometry
  SOURCES
    PlanckTest.cpp
    BandRadianceTest.cpp
    RadiometricModelTest.cpp
    GainOffsetFitTest.cpp
    TemperatureImageTest.cpp
  LINK thermolio_common_radiometry opencv_core)
target_include_directories(test_common_radiometry SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
