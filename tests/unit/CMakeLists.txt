# Unit tests: one GoogleTest executable per area (tests/unit/<area>/), labelled "unit".
# thermolio_unit_test(NAME SOURCES ... LINK ... [SLOW pattern ...]): the tests matching a SLOW pattern
# (GoogleTest filter syntax, e.g. Suite.Name or Suite.*) are labelled "slow" as well. The sanitizer pass of CI
# leaves them out (deploy/test.sh --sanitize), and `ctest -L unit -LE slow` is the quick loop; list a test
# here when it takes over 5 s under AddressSanitizer (ctest's own timing in build-asan tells).
# The target `unit-tests` builds every unit-test executable and nothing else (the sanitizer pass needs no
# programs).
add_custom_target(unit-tests)
function(thermolio_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK;SLOW" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE THERMOLIO_SOURCE_DIR="${THERMOLIO_SOURCE_DIR}")
  thermolio_target_defaults(${name})
  add_dependencies(unit-tests ${name})
  if(ARG_SLOW)
    list(JOIN ARG_SLOW ":" slow)
    gtest_discover_tests(${name} TEST_FILTER "-${slow}" PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
    gtest_discover_tests(${name} TEST_FILTER "${slow}" TEST_LIST ${name}_slow
                         PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
    # A list-valued label does not survive gtest_discover_tests' PROPERTIES; ctest includes this file after
    # the discovered tests, when their names are known.
    set(labels "${CMAKE_CURRENT_BINARY_DIR}/${name}_slow_labels.cmake")
    file(WRITE "${labels}" "if(${name}_slow)\n  set_tests_properties(\${${name}_slow} PROPERTIES LABELS \"unit;slow\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
  endif()
endfunction()

file(GLOB _areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_areas})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
