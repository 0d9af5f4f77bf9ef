# bench_thermal_imager: frames/s of the simulated thermal camera (scene temperatures -> noisy DN) for
# 640x512 on one thread, against the paper's 50 Hz (prints figures, never fails on time).
#   build/bin/bench_thermal_imager [seconds]
add_executable(bench_thermal_imager bench_thermal_imager.cpp)
target_link_libraries(bench_thermal_imager PRIVATE thermolio_sim_thermal)
thermolio_target_defaults(bench_thermal_imager)
