// The shared little-endian loads, stores and appends against hand-written byte strings, on every byte type
// the formats use.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/util/LittleEndian.hpp"

namespace thermolio::util {
namespace {

TEST(LittleEndian, LoadsReadTheLowByteFirst) {
  const std::array<std::uint8_t, 8> b{0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x88};
  EXPECT_EQ(load_u8(b.data()), 0x01u);
  EXPECT_EQ(load_u16_le(b.data()), 0x0201u);
  EXPECT_EQ(load_u32_le(b.data()), 0x04030201u);
  EXPECT_EQ(load_u64_le(b.data()), 0x8807060504030201ull);
  EXPECT_EQ(load_i32_le(b.data() + 4), static_cast<std::int32_t>(0x88070605u));
  EXPECT_LT(load_i64_le(b.data()), 0);
  const std::array<std::byte, 4> one_f32{std::byte{0x00}, std::byte{0x00}, std::byte{0x80}, std::byte{0x3F}};
  EXPECT_EQ(load_f32_le(one_f32.data()), 1.0f);
  const std::array<char, 8> two_f64{0, 0, 0, 0, 0, 0, 0, 0x40};
  EXPECT_EQ(load_f64_le(two_f64.data()), 2.0);
}

TEST(LittleEndian, StoresAndAppendsWriteWhatTheLoadsRead) {
  std::array<std::byte, 8> b{};
  store_u16_le(b.data(), 0xBEEF);
  EXPECT_EQ(b[0], std::byte{0xEF});
  EXPECT_EQ(b[1], std::byte{0xBE});
  store_u32_le(b.data(), 0xDEADBEEFu);
  EXPECT_EQ(b[3], std::byte{0xDE});
  store_u64_le(b.data(), 0x0102030405060708ull);
  EXPECT_EQ(b[0], std::byte{0x08});
  EXPECT_EQ(b[7], std::byte{0x01});

  std::vector<std::uint8_t> out;
  append_u8(out, 0xAA);
  append_u16_le(out, 0x1234);
  append_u32_le(out, 0x89ABCDEFu);
  append_u64_le(out, 0x0011223344556677ull);
  append_i32_le(out, -2);
  append_i64_le(out, -3);
  append_f32_le(out, -1.5f);
  append_f64_le(out, 0.25);
  ASSERT_EQ(out.size(), 1u + 2 + 4 + 8 + 4 + 8 + 4 + 8);
  EXPECT_EQ((std::vector<std::uint8_t>(out.begin(), out.begin() + 7)),
            (std::vector<std::uint8_t>{0xAA, 0x34, 0x12, 0xEF, 0xCD, 0xAB, 0x89}));
  const std::uint8_t* p = out.data() + 7;
  EXPECT_EQ(load_u64_le(p), 0x0011223344556677ull);
  EXPECT_EQ(load_i32_le(p + 8), -2);
  EXPECT_EQ(load_i64_le(p + 12), -3);
  EXPECT_EQ(load_f32_le(p + 20), -1.5f);
  EXPECT_EQ(load_f64_le(p + 24), 0.25);
}

TEST(LittleEndian, NeedsNoAlignment) {
  std::array<std::uint8_t, 16> b{};
  for (std::size_t offset = 0; offset < 8; ++offset) {
    store_u64_le(b.data() + offset, 0xF0E0D0C0B0A09080ull + offset);
    EXPECT_EQ(load_u64_le(b.data() + offset), 0xF0E0D0C0B0A09080ull + offset);
  }
}

}  // namespace
}  // namespace thermolio::util
