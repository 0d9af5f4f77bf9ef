# fuzz_view_requests: what a browser (or anyone on the Wi-Fi) sends the viewer's gateway, through the
# parsers that see it before anything else does: the first byte picks one of
#   0 StaticFiles' path check (safe_relative_path) and the query reader (query_parameter)
#   1 a command body (parse_command_request) and the token check
#   2 a page's WebSocket message (parse_page_message)
#   ninja -C build-fuzz fuzz_view_requests
#   build-fuzz/bin/fuzz_view_requests -max_total_time=60 /tmp/view-corpus tests/fuzz/view/corpus
thermolio_fuzz_instrumented_copy(thermolio_client_view_text LINK nlohmann_json::nlohmann_json)
thermolio_fuzz_target(fuzz_view_requests
  SOURCES fuzz_view_requests.cpp
  LINK thermolio_client_view_text_fuzz nlohmann_json::nlohmann_json)
target_include_directories(fuzz_view_requests PRIVATE ${THERMOLIO_SOURCE_DIR})
