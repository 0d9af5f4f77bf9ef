# Radiometry against analytic truth: Planck values, Wien's peak, Stefan-Boltzmann, the series form of the
# band integral; the look-up table and its inverse; DN <-> temperature with emissivity correction.
thermolio_unit_test(test_radiometry
  SOURCES
    PlanckTest.cpp
    BandRadianceTest.cpp
    RadiometricModelTest.cpp
  LINK thermolio_common_radiometry)
