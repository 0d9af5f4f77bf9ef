# fuzz_mcap_reader: arbitrary bytes through McapReader (summary, linear scan, chunk decompression).
#   ninja -C build-fuzz fuzz_mcap_reader
#   build-fuzz/bin/fuzz_mcap_reader -max_total_time=120 -dict=tests/fuzz/mcap/mcap.dict \
#       /tmp/mcap-corpus tests/fuzz/mcap/corpus
# corpus/ holds the committed seeds; fuzz_mcap_make_seeds OUT_DIR regenerates them. nested-chunk-crash.mcap
# is a finding kept as a regression seed (a Chunk record inside a chunk threw out of the reader).

thermolio_fuzz_instrumented_copy(thermolio_common_mcap LINK thermolio_common_util PkgConfig::ZSTD PkgConfig::LZ4)
thermolio_fuzz_target(fuzz_mcap_reader SOURCES fuzz_mcap_reader.cpp LINK thermolio_common_mcap_fuzz)

add_executable(fuzz_mcap_make_seeds make_seed_corpus.cpp)
target_link_libraries(fuzz_mcap_make_seeds PRIVATE thermolio_common_mcap)
thermolio_target_defaults(fuzz_mcap_make_seeds)
