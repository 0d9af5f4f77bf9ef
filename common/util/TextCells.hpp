#pragma once
// Small text parsing shared by the command-line inputs (CSV files of references and schedules, number
// lists in options): every failure names where the text came from.
#include <string>
#include <vector>

namespace thermolio::util {

// Without leading and trailing white space.
std::string trim(std::string text);

// The comma-separated cells of one CSV line, each trimmed (no quoting: our files hold numbers and names).
std::vector<std::string> split_csv_line(const std::string& line);

// The whole text as a finite number; throws std::invalid_argument "WHERE: 'TEXT' is not a number".
double parse_finite_double(const std::string& text, const std::string& where);

// "30:2:50" (from:step:to, both ends, by index so 30:0.1:31 ends exactly at 31), "32,38,48" or a mix
// ("26,30:4:50"), in the order written. Throws std::invalid_argument naming `what` and the item for a
// malformed item, a non-positive step, to < from, more than max_values values or an empty list.
std::vector<double> parse_number_list(const std::string& text, const std::string& what,
                                      std::size_t max_values = 1000);

}  // namespace thermolio::util
