#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "clients/analyze/foxglove/PointCloudPacking.hpp"
#include "common/codec/ThermalCloudCodec.hpp"

namespace thermolio::analyze::foxglove {
namespace {

float field_value(const PointCloud& cloud, std::size_t point, const PackedElementField& field) {
  float v = 0;
  std::memcpy(&v, cloud.data.data() + point * cloud.point_stride + field.offset, sizeof v);
  return v;
}

const PackedElementField* find_field(const PointCloud& cloud, const std::string& name) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

codec::ThermalCloud random_cloud(std::size_t n) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> xyz(-20.0f, 20.0f), temperature(-5.0f, 60.0f),
      intensity(0.0f, 255.0f), time(0.0f, 0.1f);
  codec::ThermalCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.position_m.push_back({xyz(rng), xyz(rng), xyz(rng)});
    c.temperature_c.push_back(temperature(rng));
    c.intensity.push_back(std::round(intensity(rng)));
    c.time_s.push_back(time(rng));
  }
  return c;
}

// The codec's output packed for Foxglove holds the codec's input, point for point within its precision (the
// kd-tree method reorders the points, so each is matched by its position).
TEST(FoxglovePointCloud, HoldsTheEncodedCloudWithinCodecPrecision) {
  const codec::ThermalCloud input = random_cloud(2000);
  const codec::EncodeOptions options;  // 2 mm, 0.02 degC, intensity 1
  const codec::ThermalCloud decoded = codec::decode(codec::encode(input, options).bytes);
  const PointCloud packed = pack_point_cloud(decoded, 123, "world", false);

  EXPECT_EQ(packed.frame_id, "world");
  EXPECT_EQ(packed.stamp_ns, 123);
  ASSERT_EQ(packed.fields.size(), 5u);
  const char* names[] = {"x", "y", "z", "temperature_c", "intensity"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(packed.fields[i].name, names[i]);
    EXPECT_EQ(packed.fields[i].offset, 4 * i);
    EXPECT_EQ(packed.fields[i].type, NumericType::Float32);
  }
  EXPECT_EQ(packed.point_stride, 20u);
  ASSERT_EQ(packed.data.size(), input.size() * 20);

  // Match by position: the nearest input point to each packed point.
  std::size_t matched = 0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    const float x = field_value(packed, i, packed.fields[0]), y = field_value(packed, i, packed.fields[1]),
                z = field_value(packed, i, packed.fields[2]);
    std::size_t best = 0;
    double best_d = 1e9;
    for (std::size_t j = 0; j < input.size(); ++j) {
      const auto& p = input.position_m[j];
      const double d = std::hypot(p[0] - x, p[1] - y, p[2] - z);
      if (d < best_d) best_d = d, best = j;
    }
    // Each precision is the codec's largest error per value (per axis for positions: EncodeOptions.hpp).
    ASSERT_LT(best_d, std::sqrt(3.0) * options.position_precision_m) << "point " << i;
    EXPECT_NEAR(field_value(packed, i, packed.fields[3]), input.temperature_c[best],
                options.temperature_precision_c);
    EXPECT_NEAR(field_value(packed, i, packed.fields[4]), input.intensity[best], options.intensity_precision);
    ++matched;
  }
  EXPECT_EQ(matched, input.size());
}

TEST(FoxglovePointCloud, CarriesOnlyTheColumnsTheCloudHas) {
  codec::ThermalCloud c;
  c.position_m = {{1, 2, 3}, {4, 5, 6}};
  PointCloud packed = pack_point_cloud(c, 0, "world", false);
  EXPECT_EQ(packed.fields.size(), 3u);
  EXPECT_EQ(packed.point_stride, 12u);
  EXPECT_FLOAT_EQ(field_value(packed, 1, packed.fields[2]), 6.0f);

  c.temperature_c = {10, 20};
  c.time_s = {0.01f, 0.02f};
  c.observations = {3, 4};
  packed = pack_point_cloud(c, 0, "world", false);
  EXPECT_EQ(packed.fields.size(), 4u) << "time_s and observations only with all_attributes";
  packed = pack_point_cloud(c, 0, "world", true);
  ASSERT_NE(find_field(packed, "time_s"), nullptr);
  ASSERT_NE(find_field(packed, "observations"), nullptr);
  EXPECT_FLOAT_EQ(field_value(packed, 1, *find_field(packed, "observations")), 4.0f);
  EXPECT_FLOAT_EQ(field_value(packed, 0, *find_field(packed, "temperature_c")), 10.0f);
  EXPECT_EQ(packed.point_stride, 24u);

  EXPECT_TRUE(pack_point_cloud(codec::ThermalCloud{}, 0, "world", false).data.empty());
}

}  // namespace
}  // namespace thermolio::analyze::foxglove
