# The radiometric calibration (paper §3.2a) against independent truth: the located source against the
# rectangle drawn, the settle test against the first-order closed form, the K/B fit against a camera with a
# known band, the effective band against a known band, the simulated camera's true response and FLIR's
# Planck-constant curve, the whole procedure on the simulated blackbody bench against the imager's truth.
# (The command's inputs and the recording path: tests/unit/clients/calib/radiometric.)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_common_calib_radiometric
  SOURCES
    SourceRoiTest.cpp
    SettleTestTest.cpp
    LinearBandFitTest.cpp
    EffectiveBandFitTest.cpp
    BlackbodyBenchTest.cpp
    CalibrationPlotTest.cpp
  LINK thermolio_common_calib_radiometric thermolio_sim_calib_blackbody opencv_imgcodecs)
