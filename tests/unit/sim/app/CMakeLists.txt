# The simulator program's sensors (LiDAR returns, range noise, thermal frames) against independent geometry;
# the blackbody camera's frame-by-frame stepping against the first-order transient in closed form.
thermolio_unit_test(test_sim_app SOURCES SimAppTest.cpp BlackbodyCameraTest.cpp LINK thermolio_sim_app)
# The benchmark options: packet loss, external IMU, no camera, static start, against what the recording holds.
thermolio_unit_test(test_sim_app_record_options SOURCES SimRecordOptionsTest.cpp LINK thermolio_sim_app)
# The LIO benchmark trajectories keep returns and well-conditioned structure in the LiDAR's view.
thermolio_unit_test(test_sim_app_benchmark_views SOURCES BenchmarkViewsTest.cpp LINK thermolio_sim_app)
# The calibration benches (blackbody-bench, checkerboard-views) against the models they run; the shipped
# simulator rig file.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_sim_app_calibration_benches SOURCES CalibrationBenchesTest.cpp
  LINK thermolio_sim_app opencv_core opencv_imgcodecs)
target_include_directories(test_sim_app_calibration_benches SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
