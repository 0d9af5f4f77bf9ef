# The LIO pipeline (common/lio/LioPipeline) driven deterministically with the estimator tests' analytic box
# room (tests/unit/lio_estimator/SyntheticRig): every scan handed out once and in order, poses against the
# known trajectory, re-initialisation on an IMU gap, a clock step back, a request and repeated divergence
# (new world frames), results independent of when they are polled; and its Livox side
# (common/livox/scan/LivoxLioPipeline): the scan assembly starts over at a re-initialisation.
thermolio_unit_test(test_lio_pipeline
  SOURCES
    LioPipelineTest.cpp
    LivoxLioPipelineTest.cpp
    ../lio_estimator/SyntheticRig.cpp
  LINK thermolio_common_lio thermolio_common_livox_scan)
