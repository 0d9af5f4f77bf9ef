#include "sim/livox/LivoxEmulatorConfig.hpp"

namespace thermolio::sim {

void validate(const LivoxEmulatorConfig& c, const std::string& where) { config::validate_keys(c, where); }

}  // namespace thermolio::sim
