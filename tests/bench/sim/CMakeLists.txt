# bench_sim_realtime: the simulator's LiDAR packets + IMU + thermal frames computed on one thread for S
# simulated seconds; CPU time per simulated second per stream and the headroom over real time (issue 3:
# >= 2x on one core). Prints figures, never fails on time.
#   build/bin/bench_sim_realtime [--seconds S] [--scene overpass|hall] [--trajectory NAME] [--lidar avia|mid70]
add_executable(bench_sim_realtime bench_sim_realtime.cpp)
target_link_libraries(bench_sim_realtime PRIVATE thermolio_sim_app CLI11::CLI11)
thermolio_target_defaults(bench_sim_realtime)
