# thermolio-calib radiometric's inputs (clients/calib/radiometric): set-point lists, the --images references
# CSV, a recording's bad frames; and the recording path (--recording): thermolio-sim's blackbody mode
# recorded in-process (sim/app record_run), cut by its schedule, analysed and scored against the imager's
# truth; and the algorithm keys the command runs with (--set and the options that are shorthands for keys).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
thermolio_unit_test(test_clients_calib_radiometric
  SOURCES
    CommandInputTest.cpp
    RecordingInputErrorsTest.cpp
    RecordingPathTest.cpp
    RadiometricConfigTest.cpp
  LINK thermolio_calib_cli_radiometric thermolio_calib_cli_radiometric_inputs thermolio_common_calib_radiometric thermolio_sim_app
       thermolio_common_recording opencv_core opencv_imgcodecs GTest::gmock
  SLOW RecordingPath.BlackbodyRecordingCalibratesAgainstTheImagersTruth)
