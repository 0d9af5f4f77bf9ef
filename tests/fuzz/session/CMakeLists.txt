# fuzz_session_manifest: a session folder's session.json (saved on one machine, read on another, edited by
# hand): any bytes either parse as a manifest or are refused with SessionError, never anything else.
#   ninja -C build-fuzz fuzz_session_manifest
#   build-fuzz/bin/fuzz_session_manifest -max_total_time=60 /tmp/session-corpus tests/fuzz/session/corpus
thermolio_fuzz_instrumented_copy(thermolio_common_session LINK nlohmann_json::nlohmann_json thermolio_common_util)
thermolio_fuzz_target(fuzz_session_manifest
  SOURCES fuzz_session_manifest.cpp
  LINK thermolio_common_session_fuzz thermolio_common_util nlohmann_json::nlohmann_json)
