# bench_livox_parse: parse rate of type-2 (extended cartesian) data packets on one core, against the Avia's
# 240 000 pts/s (prints figures, never fails on time).
#   build/bin/bench_livox_parse [seconds]
add_executable(bench_livox_parse bench_livox_parse.cpp)
target_link_libraries(bench_livox_parse PRIVATE thermolio_common_livox)
thermolio_target_defaults(bench_livox_parse)

# bench_livox_udp: the Livox link over loopback UDP — driver receive + parse throughput (points/s per core
# against the Avia's 240 000 pts/s) and the emulator's send cost at Avia rate (prints figures only).
#   build/bin/bench_livox_udp [seconds per step]
if(TARGET thermolio_sim_livox AND TARGET thermolio_daemon_lidar)
  add_executable(bench_livox_udp bench_livox_udp.cpp)
  target_link_libraries(bench_livox_udp PRIVATE thermolio_sim_livox thermolio_daemon_lidar)
  thermolio_target_defaults(bench_livox_udp)
endif()
