// The project's one CRC-32 (zlib's) against the standard check value, the bit-at-a-time definition and the
// zlib "continue from a value" convention the Livox frame checksum relies on.
#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>
#include <vector>

#include "common/util/Crc32.hpp"

namespace thermolio::util {
namespace {

std::span<const std::byte> bytes_of(std::string_view s) {
  return std::as_bytes(std::span(s.data(), s.size()));
}

std::vector<std::byte> pseudo_random_bytes(std::size_t n) {
  std::vector<std::byte> out(n);
  std::uint32_t x = 12345;
  for (auto& b : out) {
    x = x * 1664525u + 1013904223u;
    b = std::byte(static_cast<std::uint8_t>(x >> 24));
  }
  return out;
}

// Bit-at-a-time CRC-32: the definition, independent of zlib's tables.
std::uint32_t reference_crc(std::span<const std::byte> bytes, std::uint32_t register_start = 0xFFFFFFFFu) {
  std::uint32_t c = register_start;
  for (std::byte b : bytes) {
    c ^= static_cast<std::uint8_t>(b);
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32(bytes_of("123456789")), 0xCBF43926u);
  EXPECT_EQ(crc32(std::span<const std::byte>{}), 0u);
}

TEST(Crc32, ByteAndUint8SpansAgree) {
  const std::string_view text = "123456789";
  EXPECT_EQ(crc32(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size())), 0xCBF43926u);
}

TEST(Crc32, IncrementalEqualsOneShot) {
  const std::vector<std::byte> data = pseudo_random_bytes(5000);
  for (std::size_t split : {0u, 1u, 7u, 8u, 9u, 4095u}) {
    Crc32 crc;
    crc.update(std::span(data).first(split));
    crc.update(std::span(data).subspan(split));
    EXPECT_EQ(crc.value(), crc32(data)) << "split at " << split;
    EXPECT_EQ(crc32_update(crc32_update(0, std::span(data).first(split)), std::span(data).subspan(split)),
              crc32(data));
  }
  Crc32 crc;
  crc.update(data);
  crc.reset();
  EXPECT_EQ(crc.value(), 0u);
}

TEST(Crc32, MatchesTheDefinitionForEveryLengthAndAlignment) {
  const std::vector<std::byte> data = pseudo_random_bytes(3000);
  for (std::size_t offset = 0; offset < 17; ++offset) {
    for (std::size_t length = 0; length + offset <= 400; ++length) {
      const auto s = std::span(data).subspan(offset, length);
      ASSERT_EQ(crc32(s), reference_crc(s)) << "offset " << offset << " length " << length;
    }
  }
  EXPECT_EQ(crc32(data), reference_crc(data));
}

TEST(Crc32, ContinuingFromAValueStartsTheRegisterAtItsComplement) {
  // Livox SDK1's "initial value 0x564F580A": the register starts at 0x564F580A ^ 0xFFFFFFFF.
  const std::vector<std::byte> data = pseudo_random_bytes(100);
  EXPECT_EQ(crc32_update(0x564F580Au, data), reference_crc(data, 0x564F580Au ^ 0xFFFFFFFFu));
}

}  // namespace
}  // namespace thermolio::util
