# Trajectories: exact derivatives against finite differences, limits, the shipped files in their scenes,
# determinism; ground-truth writers (TUM round trip, rig.yaml).
thermolio_unit_test(test_sim_trajectory
  SOURCES
    QuinticSplineTest.cpp
    TrajectoryTest.cpp
    ShippedTrajectoriesTest.cpp
    StartHoldTest.cpp
    GroundTruthTest.cpp
  LINK thermolio_sim_trajectory thermolio_sim_rig)
