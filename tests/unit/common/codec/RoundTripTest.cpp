// encode() then decode(): every point comes back within the requested precision, measured independently
// of the codec's own report (by index for the order-keeping method, by matching for the kd-tree).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/codec/ThermalCloudCodec.hpp"
#include "tests/unit/common/codec/CloudMatching.hpp"
#include "tests/unit/common/codec/TestClouds.hpp"

namespace thermolio::codec {
namespace {

using testing::AttributeErrors;
using testing::MatchTolerance;
using testing::WhichAttributes;

MatchTolerance tolerance_of(const EncodeOptions& o) {
  return {o.position_precision_m, o.temperature_precision_c, o.intensity_precision, o.time_precision_s};
}

// Decodes, checks the columns and the errors against both the requested precision and the report's bound.
AttributeErrors check_round_trip(const ThermalCloud& original, const EncodeOptions& options) {
  const EncodedCloud encoded = encode(original, options);
  const EncodeReport& r = encoded.report;
  EXPECT_EQ(r.encoded_bytes, encoded.bytes.size());
  EXPECT_TRUE(r.all_precisions_met());
  const ThermalCloud decoded = decode(encoded.bytes);
  EXPECT_EQ(decoded.size(), original.size());
  EXPECT_EQ(decoded.has_temperature(), original.has_temperature());
  EXPECT_EQ(decoded.has_intensity(), original.has_intensity());
  EXPECT_EQ(decoded.has_time(), original.has_time());
  if (decoded.has_temperature()) {
    EXPECT_EQ(decoded.temperature_c.size(), original.size());
  }
  if (decoded.has_intensity()) {
    EXPECT_EQ(decoded.intensity.size(), original.size());
  }
  if (decoded.has_time()) {
    EXPECT_EQ(decoded.time_s.size(), original.size());
  }

  AttributeErrors e;
  if (options.keep_order) {
    e = testing::errors_by_index(original, decoded);
  } else {
    const testing::MatchResult m = testing::match_points(original, decoded, tolerance_of(options));
    EXPECT_TRUE(m.bijective()) << m.unmatched << " decoded points have no original within the precision";
    e = m.max_error;
  }
  EXPECT_LE(e.position_m, options.position_precision_m);
  EXPECT_LE(e.temperature_c, options.temperature_precision_c);
  EXPECT_LE(e.intensity, options.intensity_precision);
  EXPECT_LE(e.time_s, options.time_precision_s);
  // The report's bound is a guarantee, so it must cover what was measured.
  EXPECT_LE(e.position_m, r.position_m.max_error_bound);
  EXPECT_LE(e.temperature_c, r.temperature_c.max_error_bound);
  EXPECT_LE(e.intensity, r.intensity.max_error_bound);
  EXPECT_LE(e.time_s, r.time_s.max_error_bound);
  return e;
}

class CodecRoundTrip : public ::testing::TestWithParam<bool> {
 protected:
  EncodeOptions options() const {
    EncodeOptions o;
    o.keep_order = GetParam();
    return o;
  }
};

INSTANTIATE_TEST_SUITE_P(Method, CodecRoundTrip, ::testing::Values(false, true),
                         [](const auto& param_info) { return param_info.param ? "Sequential" : "KdTree"; });

TEST_P(CodecRoundTrip, RandomCloud) {
  const ThermalCloud cloud = testing::random_cloud(3000, 11);
  const AttributeErrors e = check_round_trip(cloud, options());
  // Quantisation really happened (a lossless path would hide a broken bound computation).
  EXPECT_GT(e.position_m, 0.0);
}

TEST_P(CodecRoundTrip, StructuredCloud) { check_round_trip(testing::structured_cloud(40), options()); }

TEST_P(CodecRoundTrip, PrecisionSweep) {
  const ThermalCloud cloud = testing::random_cloud(1500, 23, 4.0);
  for (const double position_m : {1e-4, 1e-3, 5e-3, 0.05}) {
    for (const double temperature_c : {1e-3, 0.02, 0.5}) {
      EncodeOptions o = options();
      o.position_precision_m = position_m;
      o.temperature_precision_c = temperature_c;
      o.intensity_precision = 3.0;
      o.time_precision_s = 2e-6;  // still resolves the 10 us spacing, so matching stays unambiguous
      SCOPED_TRACE("position " + std::to_string(position_m) + " temperature " +
                   std::to_string(temperature_c));
      check_round_trip(cloud, o);
    }
  }
}

TEST_P(CodecRoundTrip, EverySpeed) {
  const ThermalCloud cloud = testing::random_cloud(800, 5);
  for (int speed = 0; speed <= 10; ++speed) {
    EncodeOptions o = options();
    o.speed = speed;
    SCOPED_TRACE("speed " + std::to_string(speed));
    check_round_trip(cloud, o);
  }
}

TEST_P(CodecRoundTrip, EveryAttributeCombination) {
  for (int mask = 0; mask < 8; ++mask) {
    const WhichAttributes which{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
    SCOPED_TRACE("attribute mask " + std::to_string(mask));
    // Without time, points must be separable by the other columns alone: 300 points in 10 m are.
    check_round_trip(testing::random_cloud(300, 100 + static_cast<std::uint32_t>(mask), 10.0, which),
                     options());
  }
}

TEST_P(CodecRoundTrip, EmptyCloud) {
  ThermalCloud empty;
  const EncodedCloud e = encode(empty, options());
  EXPECT_EQ(e.bytes.size(), kContainerHeaderSize);
  EXPECT_EQ(e.report.raw_float32_bytes, 0u);
  const ThermalCloud d = decode(e.bytes);
  EXPECT_TRUE(d.empty());
  EXPECT_FALSE(d.has_temperature());
}

TEST_P(CodecRoundTrip, OnePoint) {
  ThermalCloud one;
  one.position_m = {{7.25f, -3.5f, 1.125f}};
  one.temperature_c = {31.7f};
  one.intensity = {88.0f};
  one.time_s = {0.0421f};
  const EncodedCloud e = encode(one, options());
  const ThermalCloud d = decode(e.bytes);
  ASSERT_EQ(d.size(), 1u);
  // A single value has zero extent: it comes back exactly.
  EXPECT_EQ(d.position_m[0], one.position_m[0]);
  EXPECT_EQ(d.temperature_c[0], one.temperature_c[0]);
  EXPECT_EQ(d.intensity[0], one.intensity[0]);
  EXPECT_EQ(d.time_s[0], one.time_s[0]);
}

TEST_P(CodecRoundTrip, AllPointsTheSame) {
  ThermalCloud same;
  same.position_m.assign(500, {12.5f, 0.25f, -1.5f});
  same.temperature_c.assign(500, 27.3f);
  same.intensity.assign(500, 140.0f);
  const EncodedCloud e = encode(same, options());
  EXPECT_EQ(e.report.position_m.max_error_bound, 0.0);
  const ThermalCloud d = decode(e.bytes);
  ASSERT_EQ(d.size(), 500u);
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_EQ(d.position_m[i], same.position_m[0]) << i;
    ASSERT_EQ(d.temperature_c[i], 27.3f) << i;
    ASSERT_EQ(d.intensity[i], 140.0f) << i;
  }
  // Zero extent everywhere: 500 identical points cost a few hundred bytes of stream headers, no data.
  EXPECT_LT(e.bytes.size(), 512u);
}

TEST_P(CodecRoundTrip, ReportDescribesTheEncoding) {
  const ThermalCloud cloud = testing::random_cloud(1000, 3);
  const EncodedCloud e = encode(cloud, options());
  const EncodeReport& r = e.report;
  EXPECT_EQ(r.point_count, 1000u);
  EXPECT_EQ(r.method, GetParam() ? DracoMethod::kSequential : DracoMethod::kKdTree);
  EXPECT_EQ(r.raw_float32_bytes, 1000u * 24u);
  for (const AttributeReport* a : {&r.position_m, &r.temperature_c, &r.intensity, &r.time_s}) {
    EXPECT_TRUE(a->present);
    EXPECT_GE(a->quantisation_bits, 1);
    EXPECT_LE(a->quantisation_bits, 30);
    EXPECT_LE(a->max_error_bound, a->requested_precision);
    EXPECT_GT(a->extent, 0.0);
  }
  EXPECT_EQ(r.intensity.quantisation_bits, 8);  // 0..255 at +-1
  EXPECT_GT(r.compression_ratio(), 1.0);
  EXPECT_DOUBLE_EQ(r.bytes_per_point(), static_cast<double>(e.bytes.size()) / 1000.0);

  ThermalCloud bare = cloud;
  bare.temperature_c.clear();
  bare.time_s.clear();
  const EncodedCloud b = encode(bare, options());
  EXPECT_EQ(b.report.raw_float32_bytes, 1000u * 16u);
  EXPECT_FALSE(b.report.temperature_c.present);
  EXPECT_FALSE(b.report.time_s.present);
}

TEST_P(CodecRoundTrip, EncodingIsDeterministic) {
  const ThermalCloud cloud = testing::random_cloud(700, 9);
  EXPECT_EQ(encode(cloud, options()).bytes, encode(cloud, options()).bytes);
}

TEST(CodecKeepOrder, PreservesTheInputOrderExactly) {
  const ThermalCloud cloud = testing::random_cloud(2000, 77);
  EncodeOptions o;
  o.keep_order = true;
  const ThermalCloud d = decode(encode(cloud, o).bytes);
  ASSERT_EQ(d.size(), cloud.size());
  // Point i of the output is point i of the input: its nearest original (by the other columns too) is i.
  const testing::MatchResult m = testing::match_points(cloud, d, tolerance_of(o));
  ASSERT_TRUE(m.bijective());
  for (std::size_t i = 0; i < d.size(); ++i) ASSERT_EQ(m.original_of[i], i) << i;
}

TEST(CodecKdTree, ReordersButKeepsEachPointsColumnsTogether) {
  const ThermalCloud cloud = testing::random_cloud(2000, 78);
  const EncodeOptions o;
  const ThermalCloud d = decode(encode(cloud, o).bytes);
  const testing::MatchResult m = testing::match_points(cloud, d, tolerance_of(o));
  ASSERT_TRUE(m.bijective());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < d.size(); ++i) moved += m.original_of[i] != i;
  EXPECT_GT(moved, d.size() / 2) << "kd-tree method is expected to reorder";
}

TEST(CodecEncode, RejectsBadInputNamingIt) {
  const ThermalCloud good = testing::random_cloud(10, 1);
  auto expect_kind = [](const ThermalCloud& c, const EncodeOptions& o, CodecErrorKind kind,
                        const char* needle) {
    try {
      encode(c, o);
      ADD_FAILURE() << "accepted";
    } catch (const CodecError& e) {
      EXPECT_EQ(e.kind(), kind) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  ThermalCloud ragged = good;
  ragged.temperature_c.pop_back();
  expect_kind(ragged, {}, CodecErrorKind::kInvalidCloud, "temperature_c");
  ThermalCloud nan = good;
  nan.intensity[4] = std::nanf("");
  expect_kind(nan, {}, CodecErrorKind::kInvalidCloud, "intensity of point 4");
  ThermalCloud inf = good;
  inf.position_m[2][1] = INFINITY;
  expect_kind(inf, {}, CodecErrorKind::kInvalidCloud, "position_m of point 2");
  ThermalCloud huge_range = good;
  huge_range.time_s[0] = -3e38f;
  huge_range.time_s[1] = 3e38f;
  expect_kind(huge_range, {}, CodecErrorKind::kInvalidCloud, "time_s");

  EncodeOptions o;
  o.position_precision_m = 0.0;
  expect_kind(good, o, CodecErrorKind::kInvalidOptions, "position_precision_m");
  o = {};
  o.temperature_precision_c = -0.1;
  expect_kind(good, o, CodecErrorKind::kInvalidOptions, "temperature_precision_c");
  o = {};
  o.time_precision_s = std::nan("");
  expect_kind(good, o, CodecErrorKind::kInvalidOptions, "time_precision_s");
  o = {};
  o.speed = 11;
  expect_kind(good, o, CodecErrorKind::kInvalidOptions, "speed");
}

TEST(CodecEncode, UnreachablePrecisionIsReportedNotHidden) {
  ThermalCloud far = testing::random_cloud(50, 2);
  for (auto& p : far.position_m) p[0] += 3.0e6f;  // UTM-sized coordinates: float32 resolves only 0.25 m there
  const EncodedCloud e = encode(far);
  EXPECT_FALSE(e.report.position_m.precision_met);
  EXPECT_FALSE(e.report.all_precisions_met());
  EXPECT_GT(e.report.position_m.max_error_bound, 0.002);
  EXPECT_TRUE(e.report.temperature_c.precision_met);
  EXPECT_NO_THROW(decode(e.bytes));
}

}  // namespace
}  // namespace thermolio::codec
