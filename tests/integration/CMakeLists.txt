# Integration tests: several real processes over an isolated loopback DDS domain, labelled "integration".
add_executable(thermolio-test-publish tools/test_publish.cpp)
target_link_libraries(thermolio-test-publish PRIVATE thermolio_common_dds thermolio_common_util CLI11::CLI11)
thermolio_target_defaults(thermolio-test-publish)
add_executable(thermolio-test-make-map tools/make_test_map.cpp)
target_link_libraries(thermolio-test-make-map PRIVATE thermolio_common_fusion thermolio_common_mcap thermolio_common_dds
                      CLI11::CLI11)
thermolio_target_defaults(thermolio-test-make-map)
# Synthetic thermal preview images of known content (thermolio-analyze foxglove's test).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
add_executable(thermolio-test-make-images tools/make_thermal_images.cpp)
target_link_libraries(thermolio-test-make-images PRIVATE thermolio_common_recording opencv_core opencv_imgcodecs
                      CLI11::CLI11)
target_include_directories(thermolio-test-make-images SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
thermolio_target_defaults(thermolio-test-make-images)
# The thermal previews of a recording as image files, for a test to decode with its own reader.
add_executable(thermolio-test-thermal-images tools/thermal_images.cpp)
target_link_libraries(thermolio-test-thermal-images PRIVATE thermolio_common_mcap thermolio_common_dds CLI11::CLI11
                      nlohmann_json::nlohmann_json)
thermolio_target_defaults(thermolio-test-thermal-images)

file(GLOB _itests ${CMAKE_CURRENT_SOURCE_DIR}/test_*.sh)
foreach(script ${_itests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME integration.${name} COMMAND bash ${script})
  set_tests_properties(integration.${name} PROPERTIES LABELS integration TIMEOUT 240
    ENVIRONMENT "THERMOLIO_BIN=${THERMOLIO_RUNTIME_DIR};THERMOLIO_SOURCE_DIR=${THERMOLIO_SOURCE_DIR};THERMOLIO_BUILD_DIR=${CMAKE_BINARY_DIR}")
  # A script that uses a fixed resource (e.g. GigE Vision's GVCP port 3956 on loopback) says so in a line
  # `# resource-lock: NAME[,NAME...]`; ctest then never runs it beside another holder of that lock.
  file(STRINGS ${script} _locks REGEX "^# resource-lock: ")
  if(_locks)
    list(GET _locks 0 _lock)
    string(REGEX REPLACE "^# resource-lock: *" "" _lock "${_lock}")
    string(REPLACE "," ";" _lock "${_lock}")
    set_tests_properties(integration.${name} PROPERTIES RESOURCE_LOCK "${_lock}")
  endif()
  # A script that takes minutes (several simulated sessions, heavy analysis) says so in a line
  # `# labels: slow` (more labels comma-separated), so that `ctest -L integration -LE slow` leaves it out; a
  # line `# timeout-s: N` raises its time limit above the default.
  file(STRINGS ${script} _labels REGEX "^# labels: ")
  if(_labels)
    list(GET _labels 0 _label)
    string(REGEX REPLACE "^# labels: *" "" _label "${_label}")
    string(REPLACE "," ";" _label "${_label}")
    set_tests_properties(integration.${name} PROPERTIES LABELS "integration;${_label}")
  endif()
  file(STRINGS ${script} _timeout REGEX "^# timeout-s: [0-9]+")
  if(_timeout)
    list(GET _timeout 0 _seconds)
    string(REGEX REPLACE "^# timeout-s: *" "" _seconds "${_seconds}")
    set_tests_properties(integration.${name} PROPERTIES TIMEOUT ${_seconds})
  endif()
  # Re-run cmake when a script's header changes (a new or dropped lock, label or time limit).
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${script})
endforeach()
