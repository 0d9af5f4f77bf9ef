#include "clients/analyze/JsonFile.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace thermolio::analyze {

void write_json_file(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << j.dump(2) << "\n";
  out.flush();
  if (!out) throw std::runtime_error(path + ": write error");
}

}  // namespace thermolio::analyze
