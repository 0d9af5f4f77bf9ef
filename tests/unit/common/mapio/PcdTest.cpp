#include <gtest/gtest.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstring>

#include "common/mapio/PcdWriter.hpp"
#include "common/mapio/PlyReader.hpp"
#include "tests/unit/common/mapio/TestVoxels.hpp"

namespace thermolio::mapio {
namespace {

using test::make_voxels;
using test::TempDir;

template <typename T>
T field_value(const pcl::PCLPointCloud2& cloud, std::size_t point, const std::string& name) {
  for (const auto& f : cloud.fields) {
    if (f.name == name) {
      T value{};
      EXPECT_EQ(sizeof(T), pcl::getFieldSize(f.datatype)) << name;
      std::memcpy(&value, cloud.data.data() + point * cloud.point_step + f.offset, sizeof(T));
      return value;
    }
  }
  ADD_FAILURE() << "no field " << name;
  return T{};
}

// PCL's own reader (pcl::io::loadPCDFile) gets every field back, with its type, and the values exactly.
TEST(Pcd, PclLoadsEveryFieldExactly) {
  TempDir dir;
  const auto voxels = make_voxels();
  const std::string path = dir.file("map.pcd");
  write_pcd(path, voxels, {.colormap = Colormap::kGrey, .range = TemperatureRange{0, 50}});
  EXPECT_NE(test::read_text(path).find("DATA binary\n"), std::string::npos);

  pcl::PCLPointCloud2 cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
  ASSERT_EQ(cloud.width * cloud.height, voxels.size());
  std::vector<std::string> names;
  for (const auto& f : cloud.fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "temperature", "temperature_std",
                                             "temperature_min", "temperature_max", "observations",
                                             "first_time", "last_time", "session", "voxel_size", "rgb"}));
  for (const auto& f : cloud.fields) {
    if (f.name == "observations" || f.name == "session")
      EXPECT_EQ(f.datatype, pcl::PCLPointField::UINT32);
    else if (f.name == "first_time" || f.name == "last_time")
      EXPECT_EQ(f.datatype, pcl::PCLPointField::FLOAT64);
    else
      EXPECT_EQ(f.datatype, pcl::PCLPointField::FLOAT32) << f.name;
  }
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const auto& v = voxels[i];
    EXPECT_EQ(field_value<float>(cloud, i, "x"), v.position_m.x());
    EXPECT_EQ(field_value<float>(cloud, i, "y"), v.position_m.y());
    EXPECT_EQ(field_value<float>(cloud, i, "z"), v.position_m.z());
    EXPECT_EQ(field_value<float>(cloud, i, "temperature"), v.temperature_c);
    EXPECT_EQ(field_value<float>(cloud, i, "temperature_std"), v.temperature_std_c);
    EXPECT_EQ(field_value<float>(cloud, i, "temperature_min"), v.temperature_min_c);
    EXPECT_EQ(field_value<float>(cloud, i, "temperature_max"), v.temperature_max_c);
    EXPECT_EQ(field_value<uint32_t>(cloud, i, "observations"), v.observations);
    EXPECT_EQ(field_value<double>(cloud, i, "first_time"), v.first_ns * 1e-9);
    EXPECT_EQ(field_value<double>(cloud, i, "last_time"), v.last_ns * 1e-9);
    EXPECT_EQ(field_value<uint32_t>(cloud, i, "session"), v.session_index);
    EXPECT_EQ(field_value<float>(cloud, i, "voxel_size"), v.voxel_size_m);
    const uint32_t packed = field_value<uint32_t>(cloud, i, "rgb");
    const auto expected = colour(Colormap::kGrey, range_fraction({0, 50}, v.temperature_c));
    EXPECT_EQ(packed, (uint32_t{expected[0]} << 16) | (uint32_t{expected[1]} << 8) | expected[2]) << i;
  }
}

// The stock converter of pcl-tools reads the binary file and prints it as text.
TEST(Pcd, StockToolConvertsToAscii) {
  TempDir dir;
  const auto voxels = make_voxels(12);
  const std::string path = dir.file("map.pcd");
  const std::string ascii = dir.file("ascii.pcd");
  write_pcd(path, voxels);
  std::string log;
  ASSERT_EQ(
      test::run("pcl_convert_pcd_ascii_binary '" + path + "' '" + ascii + "' 0 12", log, dir.file("log")), 0)
      << log << "\n(pcl_convert_pcd_ascii_binary is in the Debian package pcl-tools)";
  const auto pcd = test::parse_ascii_pcd(test::read_text(ascii));
  ASSERT_EQ(pcd.points, voxels.size());
  ASSERT_EQ(pcd.rows.size(), voxels.size());
  EXPECT_EQ(pcd.fields.size(), 12u);  // no rgb without a colormap
  const std::size_t t = pcd.column("temperature"), obs = pcd.column("observations"), z = pcd.column("z");
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    EXPECT_NEAR(std::stod(pcd.rows[i][t]), voxels[i].temperature_c, 1e-5) << i;
    EXPECT_NEAR(std::stod(pcd.rows[i][z]), voxels[i].position_m.z(), 1e-5) << i;
    EXPECT_EQ(std::stoull(pcd.rows[i][obs]), voxels[i].observations) << i;
  }
}

// PCL's pcl_pcd2ply turns our PCD into a PLY of its own making (its header order, a "camera" element,
// red/green/blue from the packed rgb): our PLY reader must take it, and every value must survive both steps.
TEST(Pcd, PclWrittenPlyOfOurPcdReadsBackExactly) {
  TempDir dir;
  const auto voxels = make_voxels(20);
  const std::string pcd = dir.file("map.pcd");
  const std::string ply = dir.file("pcl.ply");
  write_pcd(pcd, voxels, {.colormap = Colormap::kRainbow});
  std::string log;
  ASSERT_EQ(test::run("pcl_pcd2ply -format 1 '" + pcd + "' '" + ply + "'", log, dir.file("log")), 0) << log;
  EXPECT_NE(test::read_text(ply).find("element camera"), std::string::npos);
  const PlyCloud cloud = read_ply_cloud(ply);
  ASSERT_EQ(cloud.voxels.size(), voxels.size());
  ASSERT_EQ(cloud.rgb.size(), voxels.size());
  const auto range = robust_range(voxels);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const auto& a = cloud.voxels[i];
    const auto& v = voxels[i];
    EXPECT_EQ(a.position_m, v.position_m) << i;
    EXPECT_EQ(a.temperature_c, v.temperature_c) << i;
    EXPECT_EQ(a.temperature_max_c, v.temperature_max_c) << i;
    EXPECT_EQ(a.observations, v.observations) << i;
    EXPECT_NEAR(static_cast<double>(a.last_ns), static_cast<double>(v.last_ns), 1000) << i;
    EXPECT_EQ(a.session_index, v.session_index) << i;
    EXPECT_EQ(a.voxel_size_m, v.voxel_size_m) << i;
    EXPECT_EQ(cloud.rgb[i], colour(Colormap::kRainbow, range_fraction(range, v.temperature_c))) << i;
  }
}

TEST(Pcd, EmptyMapWritesAFilePclLoads) {
  TempDir dir;
  const std::string path = dir.file("empty.pcd");
  write_pcd(path, {});
  pcl::PCLPointCloud2 cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0) << test::read_text(path);
  EXPECT_EQ(cloud.width * cloud.height, 0u);
  EXPECT_EQ(cloud.fields.size(), 12u);
}

TEST(Pcd, UnwritablePathThrowsNamingIt) {
  try {
    write_pcd("/nonexistent/dir/map.pcd", make_voxels(3));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/map.pcd"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace thermolio::mapio
