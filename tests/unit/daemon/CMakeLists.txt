# The daemon's configuration (daemon/DaemonConfig): keys, validation, and the rig it requires for a camera.
# (The daemon's parts have their own folders here: commands/, sensors/, health/, replay/, lio/, ...)
thermolio_unit_test(test_daemon
  SOURCES
    DaemonConfigTest.cpp
    RigRequirementTest.cpp
  LINK thermolio_daemon_core thermolio_common_recording thermolio_sim_rig GTest::gmock)
