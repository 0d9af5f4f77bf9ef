# fuzz_rig_yaml: arbitrary text through RigCalibration::from_yaml, the reader of the rig file a client sends
# with calib-apply (and of every rig file a daemon, the simulator or thermolio-calib loads).
#   ninja -C build-fuzz fuzz_rig_yaml
#   build-fuzz/bin/fuzz_rig_yaml -max_total_time=60 -dict=tests/fuzz/rig/rig.dict /tmp/rig-corpus tests/fuzz/rig/corpus
# corpus/ holds the committed seeds: the default rig, a rig with a calibration section and a spectral
# response table (a simulator truth rig), and a few broken ones. yaml-cpp itself is not instrumented; the
# strict reader and the rig's checks are.
find_package(Eigen3 REQUIRED)
thermolio_fuzz_instrumented_copy(thermolio_common_rig
  LINK thermolio_common_config thermolio_common_radiometry yaml-cpp Eigen3::Eigen)
thermolio_fuzz_target(fuzz_rig_yaml
  SOURCES fuzz_rig_yaml.cpp
  LINK thermolio_common_rig_fuzz thermolio_common_config thermolio_common_radiometry yaml-cpp Eigen3::Eigen)
target_include_directories(fuzz_rig_yaml PRIVATE ${THERMOLIO_SOURCE_DIR})
