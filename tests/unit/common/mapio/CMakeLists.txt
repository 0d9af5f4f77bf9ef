# thermolio_common_mapio tests. Independent readers: PCL (pcl::io::loadPCDFile and the stock pcl-tools
# pcl_ply2pcd / pcl_convert_pcd_ascii_binary) for PLY and PCD, the copc npm package for LAS
# (test_common_mapio_las_reader, label "node": needs `npm ci --prefix tests/las-reader`), our own parsing for CSV.
find_package(PCL 1.10 REQUIRED COMPONENTS common io)
thermolio_unit_test(test_common_mapio
  SOURCES
    CloudWriterTest.cpp
    ColormapTest.cpp
    CsvTest.cpp
    LasTest.cpp
    PcdTest.cpp
    PlyTest.cpp
  LINK thermolio_common_mapio ${PCL_LIBRARIES})
target_include_directories(test_common_mapio SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

find_package(nlohmann_json REQUIRED)
add_executable(test_common_mapio_las_reader LasReaderTest.cpp)
target_link_libraries(test_common_mapio_las_reader PRIVATE thermolio_common_mapio nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main)
thermolio_target_defaults(test_common_mapio_las_reader)
add_dependencies(unit-tests test_common_mapio_las_reader)
# One ctest for the whole binary (as mcap_independent_reader), labelled so `ctest -L node` finds it.
add_test(NAME mapio_las_independent_reader COMMAND test_common_mapio_las_reader)
set_tests_properties(mapio_las_independent_reader PROPERTIES LABELS "unit;node" TIMEOUT 120
                     ENVIRONMENT "${THERMOLIO_TEST_SOURCE_ENV}")
