# thermolio-analyze's trajectory evaluation against independent truth: analytic trajectories with known
# transforms, noise and drift; TUM parsing errors; the plot decoded back with OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_clients_analyze_trajectory
  SOURCES
    TumTrajectoryTest.cpp
    AssociationTest.cpp
    DegenerateDriftTest.cpp
    TrajectoryMetricsTest.cpp
    TrajectoryPlotTest.cpp
  LINK thermolio_analyze_trajectory thermolio_analyze_plot opencv_core opencv_imgcodecs)
target_include_directories(test_clients_analyze_trajectory SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
