# bench_fusion: points/s of FrameFusion::fuse() (projection, z-buffer, bilinear DN, temperature, weight) on
# one 640x512 frame for 20k / 50k / 100k points, one thread, against the issue's >= 2 M points/s
# (prints figures, never fails on time).
#   build/bin/bench_fusion [seconds per case]
if(TARGET thermolio_common_fusion)
  add_executable(bench_fusion bench_fusion.cpp)
  target_link_libraries(bench_fusion PRIVATE thermolio_common_fusion)
  thermolio_target_defaults(bench_fusion)
endif()
