# bench_mapio_export: write throughput and file size per voxel of every export format, and read_ply's rate.
#   build/bin/bench_mapio_export [voxels=1000000] [out_dir=/tmp]
if(TARGET thermolio_common_mapio)
  add_executable(bench_mapio_export bench_mapio_export.cpp)
  target_link_libraries(bench_mapio_export PRIVATE thermolio_common_mapio)
  thermolio_target_defaults(bench_mapio_export)
endif()
