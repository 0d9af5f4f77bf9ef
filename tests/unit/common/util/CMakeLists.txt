# common/util pieces that have no other owner's tests.
thermolio_unit_test(test_common_util
                    SOURCES TextCellsTest.cpp Crc32Test.cpp LittleEndianTest.cpp PercentileTest.cpp
                    LINK thermolio_common_util)
