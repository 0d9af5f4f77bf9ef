# MCAP reader/writer tests. test_common_mcap is the fast GoogleTest suite; mcap_independent_reader checks our files
# with the reference TypeScript reader (@mcap/core, tests/mcap-reader) and needs `npm ci --prefix tests/mcap-reader`.
thermolio_unit_test(test_common_mcap
  SOURCES
    CorruptionTest.cpp
    PrimitivesTest.cpp
    RecoveryTest.cpp
    RoundTripTest.cpp
    TruncationTest.cpp
    WriterErrorTest.cpp
  LINK thermolio_common_mcap)

# Helpers of mcap_independent_reader: our writer's files for @mcap/core, our reader on @mcap/core's files.
foreach(tool mcap_write_fixture mcap_read_fixture)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE thermolio_common_mcap)
  thermolio_target_defaults(${tool})
  add_dependencies(unit-tests ${tool})
endforeach()

add_test(NAME mcap_independent_reader
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_independent_reader.sh
    $<TARGET_FILE:mcap_write_fixture> $<TARGET_FILE:mcap_read_fixture> ${THERMOLIO_SOURCE_DIR}/tests/mcap-reader
    ${CMAKE_CURRENT_BINARY_DIR}/independent-reader)
set_tests_properties(mcap_independent_reader PROPERTIES LABELS "unit;node" TIMEOUT 120)
