#pragma once
// Writing a command's JSON result to the file --out / --json names.
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace thermolio::analyze {

// Writes `j` indented by 2, with a final newline, replacing the file. Throws std::runtime_error "PATH: cannot
// open for writing" or "PATH: write error".
void write_json_file(const std::string& path, const nlohmann::json& j);

}  // namespace thermolio::analyze
