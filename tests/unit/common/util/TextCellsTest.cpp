// common/util/TextCells against hand-written expectations: the CSV cells, finite numbers only, and number
// lists in the order written with their ranges expanded by index.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "common/util/TextCells.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::util {
namespace {

TEST(TextCells, CsvCellsAreTrimmed) {
  EXPECT_EQ(split_csv_line(" a.png , 30.5,\t7 "), (std::vector<std::string>{"a.png", "30.5", "7"}));
  EXPECT_EQ(trim("  x y \n"), "x y");
  EXPECT_EQ(trim("   "), "");
}

TEST(TextCells, OnlyWholeFiniteNumbersParse) {
  EXPECT_DOUBLE_EQ(parse_finite_double("-10.25", "f"), -10.25);
  EXPECT_DOUBLE_EQ(parse_finite_double("+3e2", "f"), 300.0);
  for (const char* bad : {"", "3x", "nan", "inf", "1e999", " 3", "--1"}) {
    SCOPED_TRACE(std::string("'") + bad + "'");
    test::expect_throw_naming([&] { parse_finite_double(bad, "refs.csv line 4"); }, "refs.csv line 4");
  }
}

TEST(TextCells, NumberListsKeepTheirOrderAndEndExactly) {
  EXPECT_EQ(parse_number_list("26,30:4:50", "--x"), (std::vector<double>{26, 30, 34, 38, 42, 46, 50}));
  const std::vector<double> fine = parse_number_list("30:0.1:31", "--x");
  ASSERT_EQ(fine.size(), 11u);
  EXPECT_DOUBLE_EQ(fine.back(), 31.0);
  EXPECT_EQ(parse_number_list("40, 30", "--x"), (std::vector<double>{40, 30}));
  for (const char* bad : {"", "30:0:50", "50:2:30", "abc", "30:2", "1,,2", "0:1e-6:1"})
    EXPECT_THROW(parse_number_list(bad, "--x"), std::invalid_argument) << bad;
  EXPECT_THROW(parse_number_list("1:1:20", "--x", 10), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::util
