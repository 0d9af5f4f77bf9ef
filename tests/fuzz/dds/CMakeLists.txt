# fuzz_raw_samples: arbitrary bytes as recorded raw samples (CDR), the replay's parser, then the Livox parser.
#   ninja -C build-fuzz fuzz_raw_samples
#   build-fuzz/bin/fuzz_raw_samples -max_total_time=60 /tmp/raw-corpus tests/fuzz/dds/corpus
# corpus/ holds seeds: one message of each raw topic from a thermolio-sim recording, with the type byte first.

thermolio_fuzz_instrumented_copy(thermolio_common_dds LINK thermolio_idl CycloneDDS::ddsc)
thermolio_fuzz_target(fuzz_raw_samples SOURCES fuzz_raw_samples.cpp
                      LINK thermolio_common_dds_fuzz thermolio_common_livox_fuzz thermolio_idl CycloneDDS::ddsc)
