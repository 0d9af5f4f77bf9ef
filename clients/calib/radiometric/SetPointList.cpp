#include "clients/calib/radiometric/SetPointList.hpp"

#include <algorithm>
#include <cmath>

#include "common/util/TextCells.hpp"

namespace thermolio::calib_cli {

std::vector<double> parse_set_points(const std::string& text, const std::string& option) {
  std::vector<double> out = util::parse_number_list(text, option);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return std::abs(a - b) < 1e-6; }), out.end());
  return out;
}

bool contains_temperature(const std::vector<double>& list, double value) {
  return std::any_of(list.begin(), list.end(), [&](double v) { return std::abs(v - value) < 1e-6; });
}

}  // namespace thermolio::calib_cli
