#pragma once
// The keys a Config struct declares (keys_of<C>()) as lines of a program's help, for the option that sets
// them (`--set KEY=VALUE`): one line a key, "\n  NAME (ALLOWED): HELP", NAME after `prefix` (the group the
// program reads them under), "(ALLOWED)" left out where any value of the type goes.
#include <string>
#include <vector>

#include "common/config/Key.hpp"

namespace thermolio::config {

std::string key_help_lines(const std::vector<KeyDecl>& keys, const std::string& prefix = "");

}  // namespace thermolio::config
