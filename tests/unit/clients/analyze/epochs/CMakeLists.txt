# thermolio-analyze epochs' computation on synthetic voxels whose temperatures and frames are known by
# construction: the cell correspondence (with a transform between the frames), the weighted cell means, the
# dT statistics and curves per class, the transform file's checks and the curves' plot decoded back.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_clients_analyze_epochs
  SOURCES
    EpochGridTest.cpp
    EpochStatisticsTest.cpp
    TransformFileTest.cpp
    CurvesPlotTest.cpp
  LINK thermolio_analyze_epochs thermolio_analyze_epochs_plot opencv_core opencv_imgcodecs)
target_include_directories(test_clients_analyze_epochs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
