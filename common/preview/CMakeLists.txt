# thermolio_common_preview: the thermal preview of thermolio/thermal_image: a temperature image's grey
# range (automatic or fixed), its 8-bit mapping and the PNG / JPEG file (OpenCV in the .cpp only), and the
# schedule of frames that become previews.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_library(thermolio_common_preview
  SOURCES
    ThermalPreview.cpp
  PUBLIC_LINK thermolio_common_radiometry thermolio_common_config
  PRIVATE_LINK opencv_core opencv_imgcodecs)
target_include_directories(thermolio_common_preview SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
