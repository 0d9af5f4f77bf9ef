#include "clients/calib/radiometric/SetPointList.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace thermolio::calib_cli {
namespace {

double number(const std::string& text, const std::string& option, const std::string& item) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    throw std::invalid_argument(option + ": '" + item + "' is not a temperature or from:step:to range");
  return v;
}

}  // namespace

std::vector<double> parse_set_points(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty()) throw std::invalid_argument(option + ": empty item in '" + text + "'");
    std::vector<std::string> parts;
    std::stringstream p(item);
    std::string part;
    while (std::getline(p, part, ':')) parts.push_back(part);
    if (parts.size() == 1) {
      out.push_back(number(parts[0], option, item));
    } else if (parts.size() == 3) {
      const double from = number(parts[0], option, item), step = number(parts[1], option, item),
                   to = number(parts[2], option, item);
      if (!(step > 0.0)) throw std::invalid_argument(option + ": '" + item + "' needs a positive step");
      if (to < from) throw std::invalid_argument(option + ": '" + item + "' ends below where it starts");
      const double count = std::floor((to - from) / step + 1e-9) + 1;
      if (count > 1000) throw std::invalid_argument(option + ": '" + item + "' gives more than 1000 set points");
      for (int i = 0; i < static_cast<int>(count); ++i) out.push_back(from + i * step);
    } else {
      throw std::invalid_argument(option + ": '" + item + "' is not a temperature or from:step:to range");
    }
  }
  if (out.empty()) throw std::invalid_argument(option + ": no set points in '" + text + "'");
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return std::abs(a - b) < 1e-6; }), out.end());
  return out;
}

bool contains_temperature(const std::vector<double>& list, double value) {
  return std::any_of(list.begin(), list.end(), [&](double v) { return std::abs(v - value) < 1e-6; });
}

}  // namespace thermolio::calib_cli
