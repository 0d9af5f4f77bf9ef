# The simulator program's sensors (LiDAR returns, range noise, thermal frames) against independent geometry.
thermolio_unit_test(test_sim_app SOURCES SimAppTest.cpp LINK thermolio_sim_app)
