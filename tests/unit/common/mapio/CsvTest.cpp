#include <gtest/gtest.h>

#include <sstream>

#include "common/mapio/CsvWriter.hpp"
#include "tests/unit/common/mapio/TestVoxels.hpp"

namespace thermolio::mapio {
namespace {

using test::make_voxels;
using test::TempDir;

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// Seconds text "S.NNNNNNNNN" -> nanoseconds, by integer arithmetic (independent of the writer's code).
int64_t parse_ns(const std::string& text) {
  const bool negative = text[0] == '-';
  const std::string body = negative ? text.substr(1) : text;
  const std::size_t dot = body.find('.');
  EXPECT_EQ(body.size() - dot - 1, 9u) << text;
  const int64_t ns = std::stoll(body.substr(0, dot)) * 1'000'000'000 + std::stoll(body.substr(dot + 1));
  return negative ? -ns : ns;
}

TEST(Csv, HeaderWithUnitsAndOneVoxelPerLineExactly) {
  TempDir dir;
  const auto voxels = make_voxels();
  const std::string path = dir.file("map.csv");
  write_csv(path, voxels, {.colormap = Colormap::kIron, .range = TemperatureRange{-10, 90}});
  const auto rows = parse_csv(test::read_text(path));
  ASSERT_EQ(rows.size(), voxels.size() + 1);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"x_m", "y_m", "z_m", "temperature_c", "temperature_std_c",
                                               "temperature_min_c", "temperature_max_c", "observations",
                                               "first_time_s", "last_time_s", "session", "voxel_size_m",
                                               "red", "green", "blue"}));
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const auto& r = rows[i + 1];
    const auto& v = voxels[i];
    ASSERT_EQ(r.size(), 15u) << i;
    // strtof of the shortest representation gives back the very float.
    EXPECT_EQ(std::stof(r[0]), v.position_m.x()) << i;
    EXPECT_EQ(std::stof(r[1]), v.position_m.y()) << i;
    EXPECT_EQ(std::stof(r[2]), v.position_m.z()) << i;
    EXPECT_EQ(std::stof(r[3]), v.temperature_c) << i;
    EXPECT_EQ(std::stof(r[4]), v.temperature_std_c) << i;
    EXPECT_EQ(std::stof(r[5]), v.temperature_min_c) << i;
    EXPECT_EQ(std::stof(r[6]), v.temperature_max_c) << i;
    EXPECT_EQ(std::stoull(r[7]), v.observations) << i;
    EXPECT_EQ(parse_ns(r[8]), v.first_ns) << r[8];
    EXPECT_EQ(parse_ns(r[9]), v.last_ns) << r[9];
    EXPECT_EQ(std::stoull(r[10]), v.session_index) << i;
    EXPECT_EQ(std::stof(r[11]), v.voxel_size_m) << i;
    const auto c = colour(Colormap::kIron, range_fraction({-10, 90}, v.temperature_c));
    EXPECT_EQ(std::stoi(r[12]), c[0]);
    EXPECT_EQ(std::stoi(r[13]), c[1]);
    EXPECT_EQ(std::stoi(r[14]), c[2]);
  }
  EXPECT_EQ(rows[4][9], "-0.000000001");  // voxel 3's last_ns = -1
  EXPECT_EQ(rows[4][8], "-1.500000000");
}

TEST(Csv, WithoutColormapNoColourColumns) {
  TempDir dir;
  const std::string path = dir.file("map.csv");
  write_csv(path, make_voxels(3));
  const auto rows = parse_csv(test::read_text(path));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].size(), 12u);
  EXPECT_EQ(rows[1].size(), 12u);
}

TEST(Csv, BadRangeIsRejectedNamingThePath) {
  TempDir dir;
  const std::string path = dir.file("map.csv");
  try {
    write_csv(path, make_voxels(3), {.colormap = Colormap::kIron, .range = TemperatureRange{30, 10}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace thermolio::mapio
