# fuzz_transform_file: the transform files `thermolio-analyze epochs --transform NAME=FILE` reads (align's JSON,
# or one a user wrote): any bytes give a rigid transform or a TransformFileError, never anything else.
#   ninja -C build-fuzz fuzz_transform_file
#   build-fuzz/bin/fuzz_transform_file -max_total_time=60 /tmp/transform-corpus tests/fuzz/epochs/corpus
find_package(Eigen3 REQUIRED)
thermolio_fuzz_instrumented_copy(thermolio_analyze_epochs
  LINK thermolio_common_fusion thermolio_common_geometry thermolio_common_config Eigen3::Eigen nlohmann_json::nlohmann_json)
thermolio_fuzz_target(fuzz_transform_file
  SOURCES fuzz_transform_file.cpp
  LINK thermolio_analyze_epochs_fuzz Eigen3::Eigen nlohmann_json::nlohmann_json)
