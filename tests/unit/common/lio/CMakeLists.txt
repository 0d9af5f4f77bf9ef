# The estimator side of the LIO (common/lio): IMU propagation against closed-form motion and numerical
# Jacobians, deskew of a known scene under known motion, static initialisation, and full synthetic runs in
# an analytic box room (pose error, degeneracy, divergence and recovery, waiting for IMU, stationary flag), and
# LiDAR-only runs without IMU (a known constant twist, the wander, the motion model chosen as configured).
thermolio_unit_test(test_common_lio_estimator
  SOURCES
    DeskewTest.cpp
    EstimatorTest.cpp
    ImuPropagationTest.cpp
    LidarOnlyTest.cpp
    StaticInitialiserTest.cpp
    SyntheticRig.cpp
  LINK thermolio_common_lio)

# The map side of the LIO (common/lio): the voxel map against brute force, plane fit against known planes and
# the voxel filter against an independent voxel count. (Scan assembly from Livox packets: tests/unit/common/livox/scan.)
thermolio_unit_test(test_common_lio_map
  SOURCES
    DownsampleTest.cpp
    PlaneFitTest.cpp
    VoxelMapTest.cpp
  LINK thermolio_common_lio)

# The LIO pipeline (common/lio/LioPipeline) driven deterministically with the estimator tests' analytic box
# room (tests/unit/common/lio/SyntheticRig): every scan handed out once and in order, poses against the
# known trajectory, re-initialisation on an IMU gap, a clock step back, a request and repeated divergence
# (new world frames), results independent of when they are polled. (Its Livox side,
# common/livox/scan/LivoxLioPipeline: tests/unit/common/livox/scan.)
thermolio_unit_test(test_common_lio_pipeline
  SOURCES
    LioPipelineTest.cpp
    SyntheticRig.cpp
  LINK thermolio_common_lio)
