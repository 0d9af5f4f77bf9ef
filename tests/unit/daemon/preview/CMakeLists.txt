# The thermal preview publisher (daemon/preview): frames offered at the camera's rate come out on
# thermolio/thermal_image at preview.rate_hz, decode (OpenCV) to the scene's known temperatures, and follow a
# calibration change.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_daemon_preview
  SOURCES
    ThermalPreviewPublisherTest.cpp
    ${THERMOLIO_SOURCE_DIR}/tests/unit/common/dds/LoopbackDomain.cpp
  LINK thermolio_daemon_core opencv_core opencv_imgcodecs)
target_include_directories(test_daemon_preview SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
