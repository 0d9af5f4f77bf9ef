#pragma once
// Test support: the source tree, for tests that read files committed to it (configs, scenes, fixtures).
// ctest passes it at run time in the environment variable THERMOLIO_SOURCE_DIR (tests/unit/CMakeLists.txt
// sets it on every unit test) instead of a compile-time define, so no object file depends on the folder the
// tree was cloned into and ccache hits across CI's fresh clones. To run a test program by hand:
//   THERMOLIO_SOURCE_DIR=$PWD build/bin/test_daemon
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace thermolio::test {

// The source tree's folder. Throws std::runtime_error saying what to set when THERMOLIO_SOURCE_DIR is unset,
// empty or not a folder (GoogleTest reports it as the failure of the test that asked).
inline std::string source_dir() {
  const char* dir = std::getenv("THERMOLIO_SOURCE_DIR");
  if (dir == nullptr || *dir == '\0') {
    throw std::runtime_error(
        "THERMOLIO_SOURCE_DIR is not set: this test reads files of the source tree; run it through ctest, or "
        "set THERMOLIO_SOURCE_DIR=/path/to/thermolio (the folder holding deploy/, sim/, tests/)");
  }
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error("THERMOLIO_SOURCE_DIR '" + std::string(dir) + "' is not a folder");
  }
  return dir;
}

// A file or folder of the source tree: source_path("deploy/config/sim.yaml").
inline std::string source_path(const std::string& relative) { return source_dir() + "/" + relative; }

}  // namespace thermolio::test
