# The CPU renderer against independent truth: synthetic clouds of known geometry rendered through
# render_png, read back with OpenCV, pixels compared with the colormap and with the camera's geometry.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_common_render
  SOURCES RendererTest.cpp ViewCameraTest.cpp SplatBufferTest.cpp
  LINK thermolio_common_render opencv_core opencv_imgcodecs)
target_include_directories(test_common_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
