# fuzz_map_file: arbitrary bytes through load_map_from_bytes (the TLMAP thermal map file).
#   ninja -C build-fuzz fuzz_map_file
#   build-fuzz/bin/fuzz_map_file -max_total_time=120 -dict=tests/fuzz/fusion/map_file.dict \
#       /tmp/map-corpus tests/fuzz/fusion/corpus
# corpus/ holds the committed seeds; fuzz_map_file_make_seeds OUT_DIR regenerates them.
# Only the map's sources are instrumented (not the whole fusion library, whose projection code the loader
# never reaches); the codec (for its CRC) is linked as it is.
find_package(Eigen3 REQUIRED)
set(_map_sources
  ${THERMOLIO_SOURCE_DIR}/common/fusion/FusionConfig.cpp
  ${THERMOLIO_SOURCE_DIR}/common/fusion/ThermalVoxelMap.cpp
  ${THERMOLIO_SOURCE_DIR}/common/fusion/ThermalMapFile.cpp)
add_library(thermolio_fusion_map_fuzz STATIC ${_map_sources})
target_include_directories(thermolio_fusion_map_fuzz PUBLIC ${THERMOLIO_SOURCE_DIR})
target_link_libraries(thermolio_fusion_map_fuzz PUBLIC Eigen3::Eigen thermolio_common_codec thermolio_common_util)
target_compile_options(thermolio_fusion_map_fuzz PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-omit-frame-pointer)
thermolio_target_defaults(thermolio_fusion_map_fuzz)
thermolio_fuzz_target(fuzz_map_file SOURCES fuzz_map_file.cpp LINK thermolio_fusion_map_fuzz)

add_executable(fuzz_map_file_make_seeds make_seed_corpus.cpp ${_map_sources})
target_include_directories(fuzz_map_file_make_seeds PRIVATE ${THERMOLIO_SOURCE_DIR})
target_link_libraries(fuzz_map_file_make_seeds PRIVATE Eigen3::Eigen thermolio_common_codec thermolio_common_util)
thermolio_target_defaults(fuzz_map_file_make_seeds)
