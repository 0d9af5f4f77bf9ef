// Bits chosen from precision and range, and the bound they give (Quantisation.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/codec/Quantisation.hpp"

namespace thermolio::codec {
namespace {

TEST(CodecQuantisation, IntensityOfOneNeedsEightBitsOver255) {
  // 7 bits: step 255/127 > 2, error up to 1.004 > 1. 8 bits: step 1, error 0.5.
  const AttributeExtent extent{255.0f, 255.0f};
  const QuantisationChoice choice = choose_quantisation(1.0, extent);
  EXPECT_EQ(choice.bits, 8);
  EXPECT_TRUE(choice.precision_met);
  EXPECT_NEAR(choice.max_error_bound, 0.5, 1e-3);  // plus float32 rounding of a 255 range
  EXPECT_GT(quantisation_error_bound(7, extent), 1.0);
}

TEST(CodecQuantisation, TwoMillimetresOverThirtyMetres) {
  // step/2 <= 2 mm needs 30 / (2^b - 1) <= 4 mm, 2^b >= 7501: b = 13.
  const QuantisationChoice choice = choose_quantisation(0.002, AttributeExtent{30.0f, 25.0f});
  EXPECT_EQ(choice.bits, 13);
  EXPECT_LE(choice.max_error_bound, 0.002);
  EXPECT_GT(quantisation_error_bound(12, AttributeExtent{30.0f, 25.0f}), 0.002);
}

TEST(CodecQuantisation, ZeroExtentIsExactWithOneBit) {
  const QuantisationChoice choice = choose_quantisation(1e-9, AttributeExtent{0.0f, 31.5f});
  EXPECT_EQ(choice.bits, kMinQuantisationBits);
  EXPECT_EQ(choice.max_error_bound, 0.0);
  EXPECT_TRUE(choice.precision_met);
}

TEST(CodecQuantisation, BoundShrinksWithBitsUntilFloatResolution) {
  const AttributeExtent extent{20.0f, 40.0f};
  for (int bits = kMinQuantisationBits; bits < 22; ++bits) {
    EXPECT_LT(quantisation_error_bound(bits + 1, extent), quantisation_error_bound(bits, extent)) << bits;
  }
}

TEST(CodecQuantisation, UnreachablePrecisionIsFlaggedNotHidden) {
  // float32 resolves about 2 um at 30 m: 1 nm cannot be met at any bit count.
  const QuantisationChoice choice = choose_quantisation(1e-9, AttributeExtent{30.0f, 30.0f});
  EXPECT_FALSE(choice.precision_met);
  EXPECT_GE(choice.bits, kMinQuantisationBits);
  EXPECT_LE(choice.bits, kMaxQuantisationBits);
  EXPECT_GT(choice.max_error_bound, 1e-9);
}

TEST(CodecQuantisation, CoarsePrecisionClampsToOneBit) {
  const QuantisationChoice choice = choose_quantisation(100.0, AttributeExtent{1.0f, 1.0f});
  EXPECT_EQ(choice.bits, 1);
  EXPECT_TRUE(choice.precision_met);
}

TEST(CodecQuantisation, ExtentIsLargestComponentRange) {
  const std::vector<float> xyz{0.0f, 10.0f, -1.0f,  //
                               2.0f, 10.5f, -1.0f,  //
                               1.0f, 13.0f, -4.0f};
  const AttributeExtent e = measure_extent(xyz, 3);
  EXPECT_FLOAT_EQ(e.extent, 3.0f);
  EXPECT_FLOAT_EQ(e.max_abs, 13.0f);
}

}  // namespace
}  // namespace thermolio::codec
