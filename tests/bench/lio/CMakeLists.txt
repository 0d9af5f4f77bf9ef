# LIO benchmarks (issue 4). Print figures only; one target per block.

# bench_voxel_map: the map side on one core — VoxelMap insert rate, k=5 query time at 100 k / 1 M points,
# plane fits, and downsampling of a 24 k-point scan (against PCL's VoxelGrid when PCL is installed).
#   build/bin/bench_voxel_map [repetitions]
if(TARGET thermolio_common_lio)
  add_executable(bench_voxel_map bench_voxel_map.cpp)
  target_link_libraries(bench_voxel_map PRIVATE thermolio_common_lio)
  thermolio_target_defaults(bench_voxel_map)
  find_package(PCL 1.10 QUIET COMPONENTS common filters)
  if(PCL_FOUND)
    target_sources(bench_voxel_map PRIVATE PclVoxelGrid.cpp)
    target_compile_definitions(bench_voxel_map PRIVATE THERMOLIO_BENCH_HAVE_PCL)
    target_include_directories(bench_voxel_map SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_link_libraries(bench_voxel_map PRIVATE ${PCL_LIBRARIES})
  endif()
endif()

# bench_lio_replay: a recording's raw/lidar + raw/imu through the LIO Estimator as fast as possible; writes the
# trajectory (TUM), prints per-scan median / p99 / max processing time, iterations, peak RSS and, with the
# simulator's truth beside the file, thermolio-analyze's ATE and end drift. --set takes the daemon's lio.* keys
# (its config schema), so it links the daemon's core library.
#   build/bin/bench_lio_replay FILE.mcap [--out EST.tum] [--truth DIR] [--model avia|mid70]
if(TARGET thermolio_common_lio)
  add_executable(bench_lio_replay bench_lio_replay.cpp)
  target_link_libraries(bench_lio_replay PRIVATE thermolio_common_lio thermolio_common_livox_scan thermolio_common_recording
                        thermolio_common_rig thermolio_analyze_trajectory thermolio_common_config CLI11::CLI11)
  thermolio_target_defaults(bench_lio_replay)
endif()
