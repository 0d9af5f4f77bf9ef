# fuzz_cloud_decoder: libFuzzer on thermolio::codec::decode(), linked with an instrumented copy of the
# codec so its code carries the fuzzer's coverage and sanitizer instrumentation. Run (from the repository root):
#   build-fuzz/bin/fuzz_cloud_decoder -max_total_time=120 -max_len=4096 -dict=tests/fuzz/codec/codec.dict \
#       build-fuzz/codec-corpus tests/fuzz/codec/corpus
thermolio_fuzz_instrumented_copy(thermolio_common_codec LINK draco::draco thermolio_common_util)
thermolio_fuzz_target(fuzz_cloud_decoder SOURCES fuzz_cloud_decoder.cpp LINK thermolio_common_codec_fuzz)

# Regenerates tests/fuzz/codec/corpus/ (a plain program, not instrumented).
add_executable(make_codec_seed_corpus make_seed_corpus.cpp)
target_link_libraries(make_codec_seed_corpus PRIVATE thermolio_common_codec)
thermolio_target_defaults(make_codec_seed_corpus)
