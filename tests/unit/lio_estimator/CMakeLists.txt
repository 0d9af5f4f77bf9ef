# The estimator side of the LIO (common/lio): IMU propagation against closed-form motion and numerical
# Jacobians, deskew of a known scene under known motion, static initialisation, and full synthetic runs in
# an analytic box room (pose error, degeneracy, divergence and recovery, waiting for IMU, stationary flag).
thermolio_unit_test(test_lio_estimator
  SOURCES
    DeskewTest.cpp
    EstimatorTest.cpp
    ImuPropagationTest.cpp
    StaticInitialiserTest.cpp
    SyntheticRig.cpp
  LINK thermolio_common_lio)
