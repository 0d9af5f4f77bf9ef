# The radiometric calibration (paper §3.2a) against independent truth: the located source against the
# rectangle drawn, the settle test against the first-order closed form, the K/B fit against a camera with a
# known band, the effective band against a known band, the simulated camera's true response and FLIR's
# Planck-constant curve, the whole procedure on the simulated blackbody bench against the imager's truth,
# and the command's inputs (set-point lists, the --images references CSV, a recording's bad frames).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_calib_radiometric
  SOURCES
    SourceRoiTest.cpp
    SettleTestTest.cpp
    LinearBandFitTest.cpp
    EffectiveBandFitTest.cpp
    BlackbodyBenchTest.cpp
    CalibrationPlotTest.cpp
    CommandInputTest.cpp
    RecordingInputErrorsTest.cpp
  LINK thermolio_common_calib_radiometric thermolio_sim_calib_blackbody thermolio_calib_cli_radiometric_inputs
       thermolio_common_recording opencv_imgcodecs)

# The recording path (thermolio-calib radiometric --recording): thermolio-sim's blackbody mode recorded
# in-process (sim/app record_run), cut by its schedule, analysed and scored against the imager's truth; the
# blackbody camera's frame-by-frame stepping against the first-order transient in closed form.
thermolio_unit_test(test_calib_radiometric_recording
  SOURCES RecordingPathTest.cpp BlackbodyCameraTest.cpp
  LINK thermolio_calib_cli_radiometric_inputs thermolio_common_calib_radiometric thermolio_sim_app opencv_core
  SLOW RecordingPath.BlackbodyRecordingCalibratesAgainstTheImagersTruth)
