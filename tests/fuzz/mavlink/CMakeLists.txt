# fuzz_mavlink_datagram: arbitrary bytes through the MAVLink datagram parser and every message decoder.
#   ninja -C build-fuzz fuzz_mavlink_datagram
#   build-fuzz/bin/fuzz_mavlink_datagram -max_total_time=60 /tmp/mavlink-corpus tests/fuzz/mavlink/corpus
# corpus/ holds node-mavlink's frames (tests/data/mavlink), one per file.
thermolio_fuzz_instrumented_copy(thermolio_common_mavlink LINK thermolio_common_util)
thermolio_fuzz_target(fuzz_mavlink_datagram SOURCES fuzz_mavlink_datagram.cpp LINK thermolio_common_mavlink_fuzz)
