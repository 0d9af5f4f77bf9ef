# Fusion accuracy against the simulator's truth (issue 5, section 5). Prints figures only.
#   build/bin/bench_fusion_accuracy evaluate --map MAP.ply --trajectory EST.tum --truth FILE.truth [--json OUT]
#   build/bin/bench_fusion_accuracy perturb-rig --in rig.yaml --out rig-perturbed.yaml
#   tests/bench/fusion_accuracy/run_fusion_accuracy.sh [--bin build/bin] [--out DIR]   (the whole benchmark)
if(TARGET thermolio_sim_app AND TARGET thermolio_analyze_trajectory)
  add_executable(bench_fusion_accuracy bench_fusion_accuracy.cpp VoxelPly.cpp TruthWorld.cpp SyntheticMap.cpp)
  target_include_directories(bench_fusion_accuracy PRIVATE ${THERMOLIO_SOURCE_DIR})
  target_link_libraries(bench_fusion_accuracy PRIVATE thermolio_sim_app thermolio_analyze_trajectory
                        thermolio_common_camera thermolio_common_rig thermolio_common_mcap nlohmann_json::nlohmann_json CLI11::CLI11)
  thermolio_target_defaults(bench_fusion_accuracy)
endif()
