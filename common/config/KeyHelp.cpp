#include "common/config/KeyHelp.hpp"

namespace thermolio::config {

std::string key_help_lines(const std::vector<KeyDecl>& keys, const std::string& prefix) {
  std::string lines;
  for (const KeyDecl& k : keys) {
    const std::string allowed = k.kind->allowed();
    lines += "\n  " + prefix + k.name + (allowed.empty() ? "" : " (" + allowed + ")") + ": " + k.help;
  }
  return lines;
}

}  // namespace thermolio::config
