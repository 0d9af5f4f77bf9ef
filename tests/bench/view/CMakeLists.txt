# The gateway benchmarks (thermolio-view): run.sh starts the programs and prints the tables; this is its
# stand-in rig. Prints figures only, never fails on time.
add_executable(bench_view_publisher bench_view_publisher.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../dds/Ddsperf.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/../dds/Process.cpp)
target_include_directories(bench_view_publisher PRIVATE ${THERMOLIO_SOURCE_DIR})
target_link_libraries(bench_view_publisher PRIVATE thermolio_common_dds thermolio_common_codec thermolio_common_fusion
                      nlohmann_json::nlohmann_json CLI11::CLI11)
thermolio_target_defaults(bench_view_publisher)
