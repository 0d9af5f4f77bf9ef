# The thermal preview (common/preview): percentiles against a sorted copy, the grey mapping read back from
# the decoded file (cv::imdecode) against the input temperatures, downscaling against block means, and the
# schedule of previewed frames against counted stamps.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_common_preview
  SOURCES
    ThermalPreviewTest.cpp
    PreviewScheduleTest.cpp
  LINK thermolio_common_preview opencv_core opencv_imgcodecs)
target_include_directories(test_common_preview SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
