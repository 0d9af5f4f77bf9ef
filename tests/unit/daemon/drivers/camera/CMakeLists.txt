# The Aravis driver (daemon/drivers/camera) over loopback GigE Vision: against the simulated camera
# (sim/gige) and the stock arv-fake-gv-camera-0.8 as a camera nobody here wrote; and the driver's frame-id
# tracking. GigE Vision devices listen on the fixed GVCP port 3956 of an interface, so these tests hold the
# gige_loopback lock and never run in parallel with each other (the pure FrameIdTracker tests don't need it
# but are cheap). (The simulated camera's own clock: tests/unit/sim/gige.)
if(NOT TARGET thermolio_daemon_camera OR NOT TARGET thermolio_sim_gige)
  return()  # the driver or the simulated camera is not part of this tree (yet)
endif()
find_program(ARV_FAKE_GV_CAMERA arv-fake-gv-camera-0.8)
add_executable(test_daemon_drivers_camera
  FrameIdTrackerTest.cpp
  GigELoopbackTest.cpp
  StockFakeCameraTest.cpp)
target_link_libraries(test_daemon_drivers_camera PRIVATE thermolio_sim_gige thermolio_daemon_camera thermolio_aravis
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(test_daemon_drivers_camera PRIVATE ARV_FAKE_GV_CAMERA="${ARV_FAKE_GV_CAMERA}")
thermolio_target_defaults(test_daemon_drivers_camera)
add_dependencies(unit-tests test_daemon_drivers_camera)
gtest_discover_tests(test_daemon_drivers_camera PROPERTIES LABELS unit RESOURCE_LOCK gige_loopback
                     ENVIRONMENT "${THERMOLIO_TEST_SOURCE_ENV}" DISCOVERY_TIMEOUT 30)
