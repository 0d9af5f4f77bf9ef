#pragma once
// Set-point lists on the command line: "30:2:50" (from:step:to, both ends included), "32,38,48", or a mix
// ("-10:10:70,25").
#include <string>
#include <vector>

namespace thermolio::calib_cli {

// Sorted, duplicates removed. Throws std::invalid_argument naming `option` and the item for a malformed
// item, a non-positive step, a range of more than 1000 values or an empty list.
std::vector<double> parse_set_points(const std::string& text, const std::string& option);

// Whether `value` is in `list` (within 1e-6 K).
bool contains_temperature(const std::vector<double>& list, double value);

}  // namespace thermolio::calib_cli
