#pragma once
// Voxels with distinct, awkward values in every field (negative coordinates, stamps of today, a stamp
// before 1970, sessions, both voxel sizes), shared by the mapio tests; and small process/file helpers.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::mapio::test {

inline std::vector<fusion::VoxelRecord> make_voxels(std::size_t n = 50) {
  std::vector<fusion::VoxelRecord> voxels;
  const int64_t base_ns = 1'765'683'163'123'456'789;  // 2025-12-14 UTC
  for (std::size_t i = 0; i < n; ++i) {
    const double k = static_cast<double>(i);
    fusion::VoxelRecord v;
    v.position_m = Eigen::Vector3f(static_cast<float>(-12.5 + 0.37 * k), static_cast<float>(3.25 - 0.11 * k),
                                   static_cast<float>(0.02 * k * k - 1.5));
    v.temperature_c = static_cast<float>(-5.0 + 1.7 * k + 0.001 * k * k);
    v.temperature_std_c = static_cast<float>(0.05 * (i % 7));
    v.temperature_min_c = v.temperature_c - v.temperature_std_c * 2;
    v.temperature_max_c = v.temperature_c + v.temperature_std_c * 3;
    v.weight_sum = static_cast<float>(0.5 * (i + 1));
    v.observations = static_cast<uint32_t>(1 + i * 37);
    v.first_ns = base_ns + static_cast<int64_t>(i) * 987'654'321;
    v.last_ns = v.first_ns + static_cast<int64_t>(i % 5) * 250'000'001;
    v.session_index = static_cast<uint32_t>(i % 3);
    v.voxel_size_m = (i % 4 == 0) ? 0.005f : 0.02f;
    voxels.push_back(v);
  }
  if (n > 3) {
    voxels[3].first_ns = -1'500'000'000;  // before 1970: signs and floor division
    voxels[3].last_ns = -1;
    voxels[2].observations = 4'000'000'000u;  // beyond int32
    voxels[2].session_index = 70'000;         // beyond the LAS point source id
  }
  return voxels;
}

using TempDir = thermolio::test::ScratchDir;

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command; returns its exit status, and its stdout+stderr in `output`.
inline int run(const std::string& command, std::string& output, const std::string& log_path) {
  const int status = std::system((command + " > '" + log_path + "' 2>&1").c_str());
  output = read_text(log_path);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A PCD file in ASCII as written by PCL: header fields and the rows, each as its text words.
struct AsciiPcd {
  std::vector<std::string> fields, sizes, types, counts;
  std::size_t points = 0;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (fields[i] == name) return i;
    }
    ADD_FAILURE() << "PCD has no field " << name;
    return 0;
  }
};

inline AsciiPcd parse_ascii_pcd(const std::string& text) {
  AsciiPcd pcd;
  std::istringstream in(text);
  std::string line;
  bool data = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    if (data) {
      pcd.rows.push_back(w);
      continue;
    }
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    if (w[0] == "FIELDS")
      pcd.fields = rest;
    else if (w[0] == "SIZE")
      pcd.sizes = rest;
    else if (w[0] == "TYPE")
      pcd.types = rest;
    else if (w[0] == "COUNT")
      pcd.counts = rest;
    else if (w[0] == "POINTS")
      pcd.points = std::stoul(w[1]);
    else if (w[0] == "DATA") {
      EXPECT_EQ(w[1], "ascii");
      data = true;
    }
  }
  return pcd;
}

}  // namespace thermolio::mapio::test
