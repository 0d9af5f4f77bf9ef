# bench_dds_latency: round trips through our DDS layer (common/dds) against Cyclone's own ddsperf, two
# processes each, on one host. run.sh runs the comparison; it prints figures and never fails on time.
include(${CycloneDDS_DIR}/idlc/Generate.cmake)
# The benchmark's own type, generated for this target only (not part of idl/thermolio.idl).
idlc_generate(TARGET thermolio_bench_dds_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/BenchBlob.idl
              WARNINGS no-implicit-extensibility)

add_executable(bench_dds_latency bench_dds_latency.cpp Process.cpp Ddsperf.cpp)
target_link_libraries(bench_dds_latency PRIVATE thermolio_bench_dds_idl thermolio_common_dds CLI11::CLI11)
thermolio_target_defaults(bench_dds_latency)
