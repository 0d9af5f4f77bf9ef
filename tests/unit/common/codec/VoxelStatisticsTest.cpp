// The voxel-statistics attributes (ids 5..11, added for map tiles): each comes back within its precision,
// a cloud may carry any subset, and streams written before they existed still decode unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "common/codec/CloudAttributes.hpp"
#include "common/codec/CloudContainer.hpp"
#include "common/codec/ThermalCloudCodec.hpp"
#include "tests/unit/common/codec/CloudMatching.hpp"
#include "tests/unit/common/codec/TestClouds.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::codec {
namespace {

// A random cloud plus plausible voxel statistics: std 0-2 degC, min/max around the temperature, counts
// 1-5000, times up to an hour before the stamp, two voxel sizes.
ThermalCloud voxel_cloud(std::size_t n, std::uint32_t seed) {
  ThermalCloud c = testing::random_cloud(n, seed, 3.0, {true, false, false});
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::uniform_int_distribution<int> count(1, 5000);
  for (std::size_t i = 0; i < n; ++i) {
    const float t = c.temperature_c[i];
    c.temperature_std_c.push_back(2.0f * u01(rng));
    c.temperature_min_c.push_back(t - 3.0f * u01(rng));
    c.temperature_max_c.push_back(t + 3.0f * u01(rng));
    c.observations.push_back(static_cast<float>(count(rng)));
    const float last = -100.0f * u01(rng);
    c.last_time_s.push_back(last);
    c.first_time_s.push_back(last - 3500.0f * u01(rng));
    c.voxel_size_m.push_back(i % 3 == 0 ? 0.005f : 0.02f);
  }
  return c;
}

double max_error(const std::vector<float>& a, const std::vector<float>& b,
                 const std::vector<std::size_t>& original_of) {
  double e = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i)
    e = std::max(e, std::fabs(double(b[i]) - double(a[original_of[i]])));
  return e;
}

TEST(CodecVoxelStatistics, EveryAttributeWithinItsPrecisionBothMethods) {
  const ThermalCloud original = voxel_cloud(300, 11);
  for (const bool keep_order : {false, true}) {
    EncodeOptions o;
    o.keep_order = keep_order;
    const EncodedCloud e = encode(original, o);
    EXPECT_TRUE(e.report.all_precisions_met());
    EXPECT_TRUE(e.report.observations.present);
    EXPECT_TRUE(e.report.voxel_size_m.present);
    const ThermalCloud d = decode(e.bytes);
    ASSERT_EQ(d.size(), original.size());
    std::vector<std::size_t> original_of(d.size());
    if (keep_order) {
      for (std::size_t i = 0; i < d.size(); ++i) original_of[i] = i;
    } else {
      const testing::MatchResult m =
          testing::match_points(original, d, {o.position_precision_m, o.temperature_precision_c, 1.0, 1.0});
      ASSERT_TRUE(m.bijective());
      original_of = m.original_of;
    }
    const double tp = o.temperature_statistics_precision_c;
    EXPECT_LE(max_error(original.temperature_std_c, d.temperature_std_c, original_of), tp);
    EXPECT_LE(max_error(original.temperature_min_c, d.temperature_min_c, original_of), tp);
    EXPECT_LE(max_error(original.temperature_max_c, d.temperature_max_c, original_of), tp);
    EXPECT_LE(max_error(original.first_time_s, d.first_time_s, original_of), o.voxel_time_precision_s);
    EXPECT_LE(max_error(original.last_time_s, d.last_time_s, original_of), o.voxel_time_precision_s);
    EXPECT_LE(max_error(original.voxel_size_m, d.voxel_size_m, original_of), o.voxel_size_precision_m);
    // Counts round back to the exact integer.
    for (std::size_t i = 0; i < d.size(); ++i) {
      EXPECT_EQ(std::lround(d.observations[i]), std::lround(original.observations[original_of[i]])) << i;
    }
  }
}

TEST(CodecVoxelStatistics, AnySubsetSetsExactlyItsFlags) {
  const ThermalCloud full = voxel_cloud(40, 5);
  ThermalCloud partial = full;
  partial.temperature_std_c.clear();
  partial.first_time_s.clear();
  partial.last_time_s.clear();
  const EncodedCloud e = encode(partial);
  const std::uint16_t flags = static_cast<std::uint16_t>(e.bytes[6] | (e.bytes[7] << 8));
  EXPECT_EQ(flags & kAttributeFlagMask, attribute_flags_of(partial));
  EXPECT_EQ(flags & spec_of(CloudAttribute::kTemperatureStd).header_flag, 0);
  EXPECT_NE(flags & spec_of(CloudAttribute::kVoxelSize).header_flag, 0);
  const ThermalCloud d = decode(e.bytes);
  EXPECT_TRUE(d.temperature_std_c.empty());
  EXPECT_TRUE(d.first_time_s.empty());
  EXPECT_EQ(d.observations.size(), d.size());
  EXPECT_EQ(d.temperature_min_c.size(), d.size());
  EXPECT_TRUE(d.intensity.empty());
}

TEST(CodecVoxelStatistics, RaggedOrNonFiniteStatisticsRefusedOnEncode) {
  ThermalCloud c = voxel_cloud(10, 3);
  c.observations.pop_back();
  EXPECT_THROW(encode(c), CodecError);
  c = voxel_cloud(10, 3);
  c.last_time_s[4] = std::nanf("");
  EXPECT_THROW(encode(c), CodecError);
  EncodeOptions o;
  o.voxel_time_precision_s = 0.0;
  EXPECT_THROW(encode(voxel_cloud(10, 3), o), CodecError);
}

TEST(CodecVoxelStatistics, HeaderFlagWithoutItsAttributeIsRefused) {
  // A stream that carries temperature only, behind a header that also announces observations.
  const EncodedCloud e = encode(testing::random_cloud(20, 9, 3.0, {true, false, false}));
  ContainerHeader h = read_container_header(e.bytes, {});
  h.attribute_flags |= spec_of(CloudAttribute::kObservations).header_flag;
  const std::vector<std::uint8_t> lying =
      write_container(h, std::span(e.bytes).subspan(kContainerHeaderSize));
  EXPECT_THROW(decode(lying), CodecError);
}

TEST(CodecVoxelStatistics, StreamsFromBeforeTheExtensionStillDecode) {
  // The fuzz seeds were written by the codec before the voxel attributes existed (and are kept as they
  // are): each must decode, with the same attributes as its name says and no voxel statistics.
  const std::filesystem::path dir = thermolio::test::source_path("tests/fuzz/codec/corpus");
  for (const char* name : {"kd_attrs7.tlcd", "seq_attrs7.tlcd", "kd_structured.tlcd", "seq_attrs0.tlcd"}) {
    std::ifstream in(dir / name, std::ios::binary);
    ASSERT_TRUE(in) << name;
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    const ThermalCloud c = decode(bytes);
    EXPECT_GT(c.size(), 0u) << name;
    EXPECT_FALSE(c.has_voxel_statistics()) << name;
    EXPECT_EQ(c.has_temperature(), std::string(name) != "seq_attrs0.tlcd") << name;
  }
}

}  // namespace
}  // namespace thermolio::codec
