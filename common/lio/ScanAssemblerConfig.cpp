#include "common/lio/ScanAssemblerConfig.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace thermolio::lio {
namespace {

[[noreturn]] void refuse(const std::string& where, const char* key, double value, const char* rule) {
  std::ostringstream s;
  s << where << "." << key << " = " << value << ": " << rule;
  throw std::invalid_argument(s.str());
}

}  // namespace

void ScanAssemblerConfig::validate(const std::string& where) const {
  if (!(scan_period_s >= 0.001 && scan_period_s <= 10))
    refuse(where, "scan_period_s", scan_period_s, "must be in [0.001, 10] s");
  if (!(min_range_m >= 0 && std::isfinite(min_range_m)))
    refuse(where, "min_range_m", min_range_m, "must be finite and >= 0");
  if (!(max_range_m > min_range_m && std::isfinite(max_range_m)))
    refuse(where, "max_range_m", max_range_m, "must be finite and > min_range_m");
  if (!(backward_jump_reset_s >= scan_period_s && std::isfinite(backward_jump_reset_s)))
    refuse(where, "backward_jump_reset_s", backward_jump_reset_s, "must be finite and >= scan_period_s");
}

}  // namespace thermolio::lio
