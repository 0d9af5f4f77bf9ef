#pragma once
// Summary of a list of non-negative errors.
#include <cstddef>
#include <vector>

namespace thermolio::analyze {

struct ErrorStatistics {
  std::size_t count = 0;
  double rmse = 0, mean = 0, median = 0, max = 0;   // all 0 when count == 0
};

ErrorStatistics error_statistics(std::vector<double> errors);

}  // namespace thermolio::analyze
