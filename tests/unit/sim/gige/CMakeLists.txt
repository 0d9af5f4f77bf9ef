# The simulated GigE camera's device clock (sim/gige/DeviceClock): no sockets, so no gige_loopback lock.
if(NOT TARGET thermolio_sim_gige)
  return()  # the simulated camera is not part of this tree (yet)
endif()
thermolio_unit_test(test_sim_gige SOURCES DeviceClockTest.cpp LINK thermolio_sim_gige)
