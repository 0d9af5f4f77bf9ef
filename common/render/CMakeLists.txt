# thermolio_common_render: CPU rendering of the thermal voxel map to PNG (camera fit, z-buffered splats,
# eye-dome shading, colour bar, scale bar). OpenCV (core, imgproc, imgcodecs, freetype) in the .cpp files only.
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs freetype)
thermolio_library(thermolio_common_render
  SOURCES
    RenderConfig.cpp
    ViewCamera.cpp
    SplatBuffer.cpp
    HoleFilling.cpp
    EyeDomeLighting.cpp
    Annotations.cpp
    Renderer.cpp
  PUBLIC_LINK thermolio_common_fusion thermolio_common_mapio Eigen3::Eigen
  PRIVATE_LINK opencv_core opencv_imgproc opencv_imgcodecs opencv_freetype)
target_include_directories(thermolio_common_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
