#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "common/mapio/LasWriter.hpp"
#include "tests/unit/common/mapio/TestVoxels.hpp"

namespace thermolio::mapio {
namespace {

using test::make_voxels;
using test::TempDir;

template <typename T>
T at(const std::string& bytes, std::size_t offset) {
  T value{};
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

TEST(LasGpsTime, AdjustedStandardGpsTimeAtKnownInstants) {
  // GPS epoch 1980-01-06T00:00:00Z is GPS 0, adjusted -1e9.
  EXPECT_EQ(adjusted_standard_gps_time_s(315'964'800LL * 1'000'000'000), -1e9);
  // 2017-01-01T00:00:00Z = GPS second 1167264018 (18 leap seconds), the published value.
  EXPECT_EQ(adjusted_standard_gps_time_s(1'483'228'800LL * 1'000'000'000), 167'264'018.0);
  // One UTC second earlier, before the 2016-12-31 leap second: GPS 1167264016.
  EXPECT_EQ(adjusted_standard_gps_time_s(1'483'228'799LL * 1'000'000'000), 167'264'016.0);
  // 2000-01-01T00:00:00Z = GPS 630720013 (13 leap seconds).
  EXPECT_EQ(adjusted_standard_gps_time_s(946'684'800LL * 1'000'000'000), 630'720'013.0 - 1e9);
  // Fractions survive; before 1970 the floor division is right.
  EXPECT_NEAR(adjusted_standard_gps_time_s(1'765'683'163'123'456'789LL),
              1'765'683'163.123456789 - 315'964'800 + 18 - 1e9, 1e-6);
  EXPECT_NEAR(adjusted_standard_gps_time_s(-1), -315'964'800.000000001 - 1e9, 1e-6);
  EXPECT_TRUE(std::isfinite(adjusted_standard_gps_time_s(std::numeric_limits<int64_t>::min())));
}

TEST(LasScale, TenthMillimetreUnlessTooFar) {
  EXPECT_EQ(las_scale_m(0), 0.0001);
  EXPECT_EQ(las_scale_m(150'000), 0.0001);
  EXPECT_EQ(las_scale_m(300'000), 0.001);
  EXPECT_EQ(las_scale_m(3'000'000), 0.0);
  EXPECT_EQ(las_scale_m(std::nan("")), 0.0);
}

// The bytes at the LAS 1.4 R15 offsets (Table 3, Table 7, the Extra Bytes VLR); copc checks it independently
// in test_common_mapio_las_reader.
TEST(Las, HeaderFieldsAtSpecOffsets) {
  TempDir dir;
  const auto voxels = make_voxels();
  for (bool rgb : {false, true}) {
    const std::string path = dir.file(rgb ? "rgb.las" : "plain.las");
    ExportOptions options;
    if (rgb) options.colormap = Colormap::kIron;
    write_las(path, voxels, options);
    const std::string b = test::read_text(path);
    ASSERT_GE(b.size(), 375u);
    EXPECT_EQ(b.substr(0, 4), "LASF");
    EXPECT_EQ(at<uint16_t>(b, 6), 0x11);  // adjusted standard GPS time | WKT
    EXPECT_EQ(at<uint8_t>(b, 24), 1);
    EXPECT_EQ(at<uint8_t>(b, 25), 4);
    EXPECT_EQ(at<uint16_t>(b, 94), 375);
    EXPECT_EQ(at<uint32_t>(b, 100), 2u);
    EXPECT_EQ(at<uint8_t>(b, 104), rgb ? 7 : 6);
    const uint16_t record = at<uint16_t>(b, 105);
    EXPECT_EQ(record, (rgb ? 36 : 30) + 36);
    EXPECT_EQ(at<uint32_t>(b, 107), 0u);  // legacy count: 0 for PDRF >= 6
    EXPECT_EQ(at<uint64_t>(b, 247), voxels.size());
    EXPECT_EQ(at<uint64_t>(b, 255), voxels.size());
    EXPECT_EQ(at<double>(b, 131), 0.0001);
    const uint32_t point_offset = at<uint32_t>(b, 96);
    EXPECT_EQ(b.size(), point_offset + voxels.size() * record);
    // The second VLR is the Extra Bytes one, 8 descriptors of 192 bytes.
    const std::size_t vlr1 = 375;
    EXPECT_EQ(std::string(b.data() + vlr1 + 2), "LASF_Projection");
    EXPECT_EQ(at<uint16_t>(b, vlr1 + 18), 2112);
    const std::size_t vlr2 = vlr1 + 54 + at<uint16_t>(b, vlr1 + 20);
    EXPECT_EQ(std::string(b.data() + vlr2 + 2), "LASF_Spec");
    EXPECT_EQ(at<uint16_t>(b, vlr2 + 18), 4);
    EXPECT_EQ(at<uint16_t>(b, vlr2 + 20), 8 * 192);
    EXPECT_EQ(vlr2 + 54 + 8 * 192, point_offset);
    EXPECT_EQ(std::string(b.data() + vlr2 + 54 + 4), "temperature_c");
    EXPECT_EQ(at<uint8_t>(b, vlr2 + 54 + 2), 9);  // float
    EXPECT_EQ(std::string(b.data() + vlr2 + 54 + 160), "mean surface temperature, degC");
    // First point: temperature right after the base record.
    EXPECT_EQ(at<float>(b, point_offset + (rgb ? 36 : 30)), voxels[0].temperature_c);
    EXPECT_EQ(at<uint8_t>(b, point_offset + 14), 0x11);  // return 1 of 1
  }
}

TEST(Las, RejectsPositionsItCannotEncode) {
  TempDir dir;
  auto voxels = make_voxels(3);
  voxels[1].position_m.x() = std::numeric_limits<float>::quiet_NaN();
  const std::string path = dir.file("bad.las");
  EXPECT_THROW(write_las(path, voxels), std::invalid_argument);
  voxels[1].position_m.x() = 5e6f;  // 5000 km from the others
  try {
    write_las(path, voxels);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  voxels[1].position_m.x() = 500e3f;  // 250 km either side of the centre: 1 mm scale
  write_las(path, voxels);
  EXPECT_EQ(at<double>(test::read_text(path), 131), 0.001);
}

TEST(Las, EmptyMap) {
  TempDir dir;
  const std::string path = dir.file("empty.las");
  write_las(path, {});
  const std::string b = test::read_text(path);
  EXPECT_EQ(b.size(), at<uint32_t>(b, 96));
  EXPECT_EQ(at<uint64_t>(b, 247), 0u);
  EXPECT_EQ(at<double>(b, 179), 0.0);
}

}  // namespace
}  // namespace thermolio::mapio
