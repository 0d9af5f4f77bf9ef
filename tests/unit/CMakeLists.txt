# Unit tests: the folders mirror the source (tests/unit/common/lio tests common/lio, tests/unit/daemon/lio tests
# daemon/lio), so a file's tests are found from its path. One GoogleTest executable per folder, named after
# the path (test_common_lio_estimator, test_daemon_lio), labelled "unit".
# thermolio_unit_test(NAME SOURCES ... LINK ... [SLOW pattern ...]): the tests matching a SLOW pattern
# (GoogleTest filter syntax, e.g. Suite.Name or Suite.*) are labelled "slow" as well. The sanitizer pass of CI
# leaves them out (deploy/test.sh --sanitize), and `ctest -L unit -LE slow` is the quick loop; list a test
# here when it takes over 5 s under AddressSanitizer (ctest's own timing in build-asan tells).
# The target `unit-tests` builds every unit-test executable and nothing else (the sanitizer pass needs no
# programs).
add_custom_target(unit-tests)
# The tests that read files of the source tree find it in the environment at run time
# (tests/unit/support/SourceDir.hpp), not in a compile-time define: an absolute path in the command line made
# every test object a ccache miss in another clone.
set(THERMOLIO_TEST_SOURCE_ENV "THERMOLIO_SOURCE_DIR=${THERMOLIO_SOURCE_DIR}")
function(thermolio_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK;SLOW" ${ARGN})
  set(source_env "${THERMOLIO_TEST_SOURCE_ENV}")
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main)
  thermolio_target_defaults(${name})
  # One translation unit per test program (THERMOLIO_UNITY_BUILD): a folder's test files share most of their
  # headers (GoogleTest, Eigen, the code under test), which were 35-40 % of each file's compile time. Test
  # files therefore keep their helpers in distinct names (a folder is one program anyway).
  set_target_properties(${name} PROPERTIES UNITY_BUILD_BATCH_SIZE 0)
  add_dependencies(unit-tests ${name})
  if(ARG_SLOW)
    list(JOIN ARG_SLOW ":" slow)
    gtest_discover_tests(${name} TEST_FILTER "-${slow}" PROPERTIES LABELS unit ENVIRONMENT "${source_env}"
                         DISCOVERY_TIMEOUT 30)
    gtest_discover_tests(${name} TEST_FILTER "${slow}" TEST_LIST ${name}_slow
                         PROPERTIES LABELS unit ENVIRONMENT "${source_env}" DISCOVERY_TIMEOUT 30)
    # A list-valued label does not survive gtest_discover_tests' PROPERTIES; ctest includes this file after
    # the discovered tests, when their names are known.
    set(labels "${CMAKE_CURRENT_BINARY_DIR}/${name}_slow_labels.cmake")
    file(WRITE "${labels}" "if(${name}_slow)\n  set_tests_properties(\${${name}_slow} PROPERTIES LABELS \"unit;slow\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS unit ENVIRONMENT "${source_env}" DISCOVERY_TIMEOUT 30)
  endif()
endfunction()

# Every folder below with a CMakeLists.txt is a test area, at any depth (tests/unit/daemon and
# tests/unit/daemon/lio alike). Found by a glob rather than listed per tree level: the tree is already the
# list, and an area missing from a hand-written list would drop its tests without a word. The folders between
# (tests/unit/common/calib) only group and hold no CMakeLists.txt; support/ holds shared helpers.
file(GLOB_RECURSE _area_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT _area_lists)
foreach(list_file ${_area_lists})
  get_filename_component(dir ${list_file} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
