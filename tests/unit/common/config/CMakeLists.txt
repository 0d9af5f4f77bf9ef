thermolio_unit_test(test_common_config
  SOURCES
    LoadTest.cpp
    SetTest.cpp
    OutputTest.cpp
    KeyTest.cpp
    TreeTest.cpp
  LINK thermolio_common_config GTest::gmock)
