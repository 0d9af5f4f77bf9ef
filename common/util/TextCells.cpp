#include "common/util/TextCells.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace thermolio::util {

std::string trim(std::string text) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  text.erase(text.begin(), std::find_if(text.begin(), text.end(), not_space));
  text.erase(std::find_if(text.rbegin(), text.rend(), not_space).base(), text.end());
  return text;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  return out;
}

double parse_finite_double(const std::string& text, const std::string& where) {
  double v = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars takes no '+'
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
    throw std::invalid_argument(where + ": '" + text + "' is not a number");
  return v;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& what, std::size_t max_values) {
  std::vector<double> out;
  std::stringstream items(text);
  std::string item;
  const auto fail = [&](const std::string& why) { throw std::invalid_argument(what + ": '" + item + "' " + why); };
  while (std::getline(items, item, ',')) {
    item = trim(item);
    if (item.empty()) throw std::invalid_argument(what + ": empty item in '" + text + "'");
    std::vector<std::string> parts;
    std::stringstream p(item);
    std::string part;
    while (std::getline(p, part, ':')) parts.push_back(part);
    if (parts.size() == 1) {
      out.push_back(parse_finite_double(parts[0], what));
    } else if (parts.size() == 3) {
      const double from = parse_finite_double(parts[0], what), step = parse_finite_double(parts[1], what),
                   to = parse_finite_double(parts[2], what);
      if (!(step > 0.0)) fail("needs a positive step");
      if (to < from) fail("ends below where it starts");
      if ((to - from) / step >= double(max_values)) fail("gives more than " + std::to_string(max_values) + " values");
      for (std::size_t k = 0; from + double(k) * step <= to + 1e-9 * step; ++k) out.push_back(from + double(k) * step);
    } else {
      fail("is not a number or a from:step:to range");
    }
    if (out.size() > max_values) throw std::invalid_argument(what + ": more than " + std::to_string(max_values) + " values");
  }
  if (out.empty()) throw std::invalid_argument(what + ": no values in '" + text + "'");
  return out;
}

}  // namespace thermolio::util
