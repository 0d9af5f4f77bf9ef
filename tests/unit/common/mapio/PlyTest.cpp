#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "common/mapio/PlyReader.hpp"
#include "common/mapio/PlyWriter.hpp"
#include "tests/unit/common/mapio/TestVoxels.hpp"

namespace thermolio::mapio {
namespace {

using test::make_voxels;
using test::TempDir;

constexpr int64_t kTimeToleranceNs = 1000;  // a double of seconds near 1.7e9 resolves ~0.24 µs

void expect_same_voxel(const fusion::VoxelRecord& a, const fusion::VoxelRecord& b, std::size_t i) {
  EXPECT_EQ(a.position_m, b.position_m) << i;
  EXPECT_EQ(a.temperature_c, b.temperature_c) << i;
  EXPECT_EQ(a.temperature_std_c, b.temperature_std_c) << i;
  EXPECT_EQ(a.temperature_min_c, b.temperature_min_c) << i;
  EXPECT_EQ(a.temperature_max_c, b.temperature_max_c) << i;
  EXPECT_EQ(a.observations, b.observations) << i;
  EXPECT_NEAR(static_cast<double>(a.first_ns), static_cast<double>(b.first_ns), kTimeToleranceNs) << i;
  EXPECT_NEAR(static_cast<double>(a.last_ns), static_cast<double>(b.last_ns), kTimeToleranceNs) << i;
  EXPECT_EQ(a.session_index, b.session_index) << i;
  EXPECT_EQ(a.voxel_size_m, b.voxel_size_m) << i;
}

TEST(Ply, HeaderIsBinaryLittleEndianWithTheContractProperties) {
  TempDir dir;
  const auto voxels = make_voxels(10);
  const std::string path = dir.file("map.ply");
  write_ply(path, voxels, {.colormap = Colormap::kIron, .range = TemperatureRange{0, 10}});
  const std::string text = test::read_text(path);
  const std::size_t end = text.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  const std::string header = text.substr(0, end + 11);
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u) << header;
  const std::string properties =
      "element vertex 10\nproperty float x\nproperty float y\nproperty float z\nproperty float temperature\n"
      "property float temperature_std\nproperty float temperature_min\nproperty float temperature_max\n"
      "property uint observations\nproperty double first_time\nproperty double last_time\nproperty uint "
      "session\n"
      "property float voxel_size\nproperty uchar red\nproperty uchar green\nproperty uchar "
      "blue\nend_header\n";
  EXPECT_NE(header.find(properties), std::string::npos) << header;
  EXPECT_NE(header.find("comment colormap iron range_c 0 10\n"), std::string::npos) << header;
  EXPECT_NE(header.find("comment temperature_range_c -5 10.381\n"), std::string::npos) << header;
  EXPECT_NE(header.find("degC"), std::string::npos) << header;
  EXPECT_EQ(text.size(), header.size() + 10 * (12 + 16 + 4 + 16 + 4 + 4 + 3));
  // First vertex, decoded by hand from the bytes.
  float x = 0;
  std::memcpy(&x, text.data() + header.size(), 4);
  EXPECT_EQ(x, voxels[0].position_m.x());
  double first_time = 0;
  std::memcpy(&first_time, text.data() + header.size() + 32, 8);
  EXPECT_DOUBLE_EQ(first_time, voxels[0].first_ns * 1e-9);
}

TEST(Ply, RoundTripsThroughOurReader) {
  TempDir dir;
  const auto voxels = make_voxels();
  for (bool rgb : {false, true}) {
    const std::string path = dir.file(rgb ? "rgb.ply" : "plain.ply");
    ExportOptions options;
    if (rgb) options.colormap = Colormap::kRainbow;
    write_ply(path, voxels, options);
    const PlyCloud cloud = read_ply_cloud(path);
    ASSERT_EQ(cloud.voxels.size(), voxels.size());
    for (std::size_t i = 0; i < voxels.size(); ++i) expect_same_voxel(cloud.voxels[i], voxels[i], i);
    if (rgb) {
      const auto range = robust_range(voxels);
      ASSERT_EQ(cloud.rgb.size(), voxels.size());
      for (std::size_t i = 0; i < voxels.size(); ++i) {
        EXPECT_EQ(cloud.rgb[i], colour(Colormap::kRainbow, range_fraction(range, voxels[i].temperature_c)))
            << i;
      }
    } else {
      EXPECT_TRUE(cloud.rgb.empty());
    }
    EXPECT_FALSE(cloud.comments.empty());
  }
}

TEST(Ply, ExtraUintPropertiesFollowTheVoxelSizeAndOurReaderSkipsThem) {
  TempDir dir;
  const auto voxels = make_voxels(5);
  const std::vector<uint32_t> views{1, 2, 3, 2, 1};
  const std::string path = dir.file("views.ply");
  ExportOptions options{.colormap = Colormap::kGrey};
  options.extra_properties.push_back({"views", views});
  write_ply(path, voxels, options);
  const std::string text = test::read_text(path);
  const std::size_t end = text.find("end_header\n") + 11;
  EXPECT_NE(text.substr(0, end).find("property float voxel_size\nproperty uint views\nproperty uchar red\n"),
            std::string::npos);
  const std::size_t record = 12 + 16 + 4 + 16 + 4 + 4 + 4 + 3;
  ASSERT_EQ(text.size(), end + 5 * record);
  for (std::size_t i = 0; i < 5; ++i) {
    uint32_t v = 0;
    std::memcpy(&v, text.data() + end + i * record + 56, 4);
    EXPECT_EQ(v, views[i]) << i;
  }
  const PlyCloud cloud = read_ply_cloud(path);
  ASSERT_EQ(cloud.voxels.size(), voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i) expect_same_voxel(cloud.voxels[i], voxels[i], i);
  // One value per voxel, or the writer says so naming the file.
  const std::vector<uint32_t> short_views{1, 2};
  ExportOptions wrong;
  wrong.extra_properties.push_back({"views", short_views});
  try {
    write_ply(dir.file("wrong.ply"), voxels, wrong);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wrong.ply: extra property 'views' has 2 values for 5 voxels"),
              std::string::npos)
        << e.what();
  }
}

TEST(Ply, EmptyMapWritesAValidFile) {
  TempDir dir;
  const std::string path = dir.file("empty.ply");
  write_ply(path, {});
  EXPECT_TRUE(read_ply(path).empty());
}

TEST(Ply, ReadsAsciiWithOtherPropertyOrderTypesAndElements) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment hand-made\r\n"
      "element face 1\nproperty list uchar int vertex_indices\n"
      "element vertex 2\nproperty double temperature\nproperty uchar intensity\nproperty double z\n"
      "property short x\nproperty float y\nproperty ushort observations\nproperty list uchar float normals\n"
      "element camera 1\nproperty float f\nend_header\n"
      "3 0 1 1\n"
      "21.5 7 -3.25 4 0.5 12 2 0 1\n"
      "+19 0 1e1 -2 1.5 65535 0\n"
      "800\n";
  const auto bytes = std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size());
  const PlyCloud cloud = parse_ply(bytes, "hand.ply");
  ASSERT_EQ(cloud.voxels.size(), 2u);
  EXPECT_EQ(cloud.voxels[0].position_m, Eigen::Vector3f(4, 0.5f, -3.25f));
  EXPECT_EQ(cloud.voxels[0].temperature_c, 21.5f);
  EXPECT_EQ(cloud.voxels[0].observations, 12u);
  EXPECT_EQ(cloud.voxels[1].position_m, Eigen::Vector3f(-2, 1.5f, 10));
  EXPECT_EQ(cloud.voxels[1].temperature_c, 19.0f);
  EXPECT_EQ(cloud.voxels[1].observations, 65535u);
  ASSERT_EQ(cloud.comments.size(), 1u);
  EXPECT_EQ(cloud.comments[0], "hand-made");
}

TEST(Ply, AcceptsCloudCompareScalarPrefix) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "property float scalar_temperature\nproperty float scalar_observations\nend_header\n1 2 3 36.6 9\n";
  const PlyCloud cloud =
      parse_ply(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "cc.ply");
  ASSERT_EQ(cloud.voxels.size(), 1u);
  EXPECT_EQ(cloud.voxels[0].temperature_c, 36.6f);
  EXPECT_EQ(cloud.voxels[0].observations, 9u);
}

TEST(Ply, ReadsBinaryBigEndian) {
  std::string text =
      "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nproperty int16 temperature\nend_header\n";
  auto put_be = [&text](const void* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) text += static_cast<const char*>(p)[n - 1 - i];
  };
  const float xyz[3] = {1.25f, -2.5f, 3.0f};
  for (float f : xyz) put_be(&f, 4);
  const int16_t t = -40;
  put_be(&t, 2);
  const PlyCloud cloud =
      parse_ply(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "be.ply");
  ASSERT_EQ(cloud.voxels.size(), 1u);
  EXPECT_EQ(cloud.voxels[0].position_m, Eigen::Vector3f(1.25f, -2.5f, 3.0f));
  EXPECT_EQ(cloud.voxels[0].temperature_c, -40.0f);
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_ply(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "bad.ply");
    ADD_FAILURE() << "no exception for: " << fragment;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.ply: ", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(Ply, BadInputThrowsNamingTheFile) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
  expect_error("", "header ends without end_header");
  expect_error("PLY\nformat ascii 1.0\nend_header\n", "not a PLY file");
  expect_error("ply\nformat ascii 1.0\nend_header\n", "no vertex element");
  expect_error(head + "end_header\n1 2 3\n", "no property 'temperature'");
  expect_error("ply\nformat zip 1.0\nend_header\n", "unknown PLY format");
  expect_error(head + "property quad temperature\nend_header\n", "unknown property type");
  expect_error(head + "property float temperature\nend_header\n1 2 3\n", "truncated");
  expect_error(head + "property float temperature\nend_header\n1 2 3 warm\n", "'warm' is not a number");
  expect_error(head + "property float temperature\nproperty int observations\nend_header\n1 2 3 4 -5\n",
               "not an unsigned 32-bit integer");
  expect_error(head + "property float temperature\nproperty double first_time\nend_header\n1 2 3 4 1e300\n",
               "not a time");
  expect_error(head + "property double temperature\nend_header\n1 2 3 1e300\n", "out of range of a float");
  expect_error(
      "ply\nformat binary_little_endian 1.0\nelement vertex 99999999999\nproperty float x\n"
      "property float y\nproperty float z\nproperty float temperature\nend_header\n0000",
      "truncated");
  try {
    read_ply("/nonexistent/dir/map.ply");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/map.ply"), std::string::npos);
  }
}

TEST(Ply, TruncatedBinaryFileThrows) {
  TempDir dir;
  const std::string path = dir.file("cut.ply");
  write_ply(path, make_voxels(20));
  std::string text = test::read_text(path);
  text.resize(text.size() - 7);
  try {
    parse_ply(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), path);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

// PCL's PLY reader (through the stock pcl_ply2pcd of pcl-tools) reads our file: the independent check that
// standard tools see every property with its value.
TEST(Ply, PclReadsEveryProperty) {
  TempDir dir;
  const auto voxels = make_voxels();
  const std::string ply = dir.file("map.ply");
  const std::string pcd = dir.file("map.pcd");
  write_ply(ply, voxels, {.colormap = Colormap::kIron});
  std::string log;
  ASSERT_EQ(test::run("pcl_ply2pcd -format 0 '" + ply + "' '" + pcd + "'", log, dir.file("log")), 0)
      << log << "\n(pcl_ply2pcd is in the Debian package pcl-tools: deploy/install-deps.sh installs it)";
  const test::AsciiPcd cloud = test::parse_ascii_pcd(test::read_text(pcd));
  ASSERT_EQ(cloud.points, voxels.size());
  ASSERT_EQ(cloud.rows.size(), voxels.size());
  const std::size_t x = cloud.column("x"), y = cloud.column("y"), z = cloud.column("z");
  const std::size_t t = cloud.column("temperature"), ts = cloud.column("temperature_std");
  const std::size_t tmin = cloud.column("temperature_min"), tmax = cloud.column("temperature_max");
  const std::size_t obs = cloud.column("observations"), first = cloud.column("first_time");
  const std::size_t last = cloud.column("last_time"), session = cloud.column("session");
  const std::size_t size = cloud.column("voxel_size"), rgb = cloud.column("rgb");
  EXPECT_EQ(cloud.types[obs], "U");
  EXPECT_EQ(cloud.types[first], "F");
  EXPECT_EQ(cloud.sizes[first], "8");
  const auto range = robust_range(voxels);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const auto& row = cloud.rows[i];
    const auto& v = voxels[i];
    auto near = [&](std::size_t col, double expected, double tol) {
      EXPECT_NEAR(std::stod(row[col]), expected, tol) << "point " << i << " field " << cloud.fields[col];
    };
    near(x, v.position_m.x(), 1e-5);
    near(y, v.position_m.y(), 1e-5);
    near(z, v.position_m.z(), 1e-5);
    near(t, v.temperature_c, 1e-4);
    near(ts, v.temperature_std_c, 1e-5);
    near(tmin, v.temperature_min_c, 1e-4);
    near(tmax, v.temperature_max_c, 1e-4);
    EXPECT_EQ(std::stoull(row[obs]), v.observations) << i;
    EXPECT_EQ(std::stoull(row[session]), v.session_index) << i;
    // PCL prints doubles with 8 significant digits in ASCII PCD: seconds near 1.7e9 to ~100 s.
    near(first, v.first_ns * 1e-9, std::fabs(v.first_ns * 1e-9) * 1e-7 + 1e-9);
    near(last, v.last_ns * 1e-9, std::fabs(v.last_ns * 1e-9) * 1e-7 + 1e-9);
    near(size, v.voxel_size_m, 1e-7);
    // rgb: PCL packs red/green/blue into the bits of one float field (0x00RRGGBB).
    // PCL's ASCII writer prints the rgb field as the unsigned integer of its bits.
    const uint32_t bits = static_cast<uint32_t>(std::stoul(row[rgb]));
    const auto expected = colour(Colormap::kIron, range_fraction(range, v.temperature_c));
    EXPECT_EQ((bits >> 16) & 0xff, expected[0]) << i;
    EXPECT_EQ((bits >> 8) & 0xff, expected[1]) << i;
    EXPECT_EQ(bits & 0xff, expected[2]) << i;
  }
}

}  // namespace
}  // namespace thermolio::mapio
