#include "common/util/Folders.hpp"

#include <stdexcept>
#include <system_error>

namespace thermolio::util {

std::filesystem::path create_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create the folder: " + ec.message());
  return dir;
}

void create_parent_folder(const std::filesystem::path& file) {
  if (file.has_parent_path()) create_folder(file.parent_path());
}

}  // namespace thermolio::util
