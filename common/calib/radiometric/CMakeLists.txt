# thermolio_common_calib_radiometric: the radiometric calibration of paper §3.2a from blackbody frames:
# locating the source and its ROI, the DN-drift settle test, the K/B fit over the nominal band with
# left-out validation, the effective-band model that holds over the working range, and the report's plot.
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
thermolio_library(thermolio_common_calib_radiometric
  SOURCES
    SourceRoi.cpp
    SettleTest.cpp
    LinearBandFit.cpp
    EffectiveBandFit.cpp
    BlackbodyMeasurement.cpp
    CalibrationPlot.cpp
    TruthComparison.cpp
  PUBLIC_LINK thermolio_common_config thermolio_common_radiometry opencv_core
  PRIVATE_LINK opencv_imgproc opencv_imgcodecs Eigen3::Eigen)
target_include_directories(thermolio_common_calib_radiometric SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
