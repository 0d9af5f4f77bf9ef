# thermolio-sim: scenes + sensor models + wire-protocol emulators = a simulated rig, live or into MCAP; and the
# calibration benches (blackbody series, checkerboard views) into image folders for thermolio-calib --sim.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_library(thermolio_sim_app
  SOURCES
    SimulatedWorld.cpp
    SimOptions.cpp
    LivoxSetup.cpp
    SimulatedSensors.cpp
    SceneLidarSource.cpp
    TrajectoryImuSource.cpp
    SceneSampleAssembly.cpp
    EdgeSupersampler.cpp
    ThermalRenderer.cpp
    TruthFolder.cpp
    RecordRun.cpp
    LiveRun.cpp
    AheadRenderer.cpp
    BlackbodySchedule.cpp
    BlackbodyCamera.cpp
    BlackbodyBenchRun.cpp
    CheckerboardViewsRun.cpp
  PUBLIC_LINK thermolio_sim_scene thermolio_sim_thermal thermolio_sim_trajectory thermolio_sim_livox thermolio_sim_mavlink
              thermolio_sim_gige thermolio_sim_calib_blackbody thermolio_common_recording thermolio_common_rig thermolio_common_util
              thermolio_sim_calib_checkerboard thermolio_sim_rig spdlog::spdlog yaml-cpp Threads::Threads
  PRIVATE_LINK opencv_imgcodecs)
thermolio_program(thermolio-sim SOURCES main.cpp LINK thermolio_sim_app CLI11::CLI11)
