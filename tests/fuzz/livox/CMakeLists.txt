# fuzz_livox_packets: arbitrary bytes through decode_frame (+ every typed message) and parse_data_packet.
#   ninja -C build-fuzz fuzz_livox_packets
#   build-fuzz/bin/fuzz_livox_packets -max_total_time=60 /tmp/livox-corpus tests/fuzz/livox/corpus
# corpus/ holds the committed seeds; fuzz_livox_make_seeds OUT_DIR regenerates them.

thermolio_fuzz_instrumented_copy(thermolio_common_livox LINK thermolio_common_util)
thermolio_fuzz_target(fuzz_livox_packets SOURCES fuzz_livox_packets.cpp LINK thermolio_common_livox_fuzz)

add_executable(fuzz_livox_make_seeds make_seed_corpus.cpp)
target_link_libraries(fuzz_livox_make_seeds PRIVATE thermolio_common_livox)
thermolio_target_defaults(fuzz_livox_make_seeds)
