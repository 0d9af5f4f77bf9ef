// decode() on bytes it did not write: every failure is a CodecError, never a crash or a huge allocation.
// (tests/fuzz/codec/ drives the same entry point with libFuzzer for longer.)
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "common/codec/CloudContainer.hpp"
#include "common/codec/DracoStreamCheck.hpp"
#include "common/codec/ThermalCloudCodec.hpp"
#include "tests/unit/common/codec/TestClouds.hpp"

namespace thermolio::codec {
namespace {

using Bytes = std::vector<std::uint8_t>;

// True when decode() threw a CodecError (its kind in *kind); false when it accepted the bytes.
bool decode_fails(std::span<const std::uint8_t> bytes, CodecErrorKind* kind = nullptr,
                  const DecodeOptions& options = {}) {
  try {
    decode(bytes, options);
  } catch (const CodecError& e) {
    if (kind != nullptr) *kind = e.kind();
    return true;
  }
  return false;
}

Bytes small_encoding(bool keep_order) {
  EncodeOptions o;
  o.keep_order = keep_order;
  return encode(testing::random_cloud(40, 4242), o).bytes;
}

ContainerHeader header_of(const Bytes& bytes) { return read_container_header(bytes, {}); }

// The payload of `bytes` re-wrapped with a correct CRC: what a hostile but well-formed sender produces.
Bytes rewrap(const ContainerHeader& header, const Bytes& payload) { return write_container(header, payload); }

class CodecHostile : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Method, CodecHostile, ::testing::Values(false, true),
                         [](const auto& param_info) { return param_info.param ? "Sequential" : "KdTree"; });

TEST_P(CodecHostile, EveryPrefixIsTruncated) {
  const Bytes good = small_encoding(GetParam());
  ASSERT_NO_THROW(decode(good));
  for (std::size_t n = 0; n < good.size(); ++n) {
    CodecErrorKind kind{};
    ASSERT_TRUE(decode_fails(std::span(good).first(n), &kind)) << "prefix of " << n << " bytes decoded";
    ASSERT_EQ(kind, CodecErrorKind::kTruncated) << "prefix of " << n << " bytes: " << to_string(kind);
  }
}

TEST_P(CodecHostile, EverySingleBitFlipIsDetected) {
  const Bytes good = small_encoding(GetParam());
  for (std::size_t byte = 0; byte < good.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      Bytes b = good;
      b[byte] ^= static_cast<std::uint8_t>(1u << bit);
      ASSERT_TRUE(decode_fails(b)) << "flip of bit " << bit << " of byte " << byte << " went unnoticed";
    }
  }
}

TEST_P(CodecHostile, PayloadStreamMustMatchTheHeader) {
  const Bytes good = small_encoding(GetParam());
  const ContainerHeader h = header_of(good);
  const Bytes payload(good.begin() + kContainerHeaderSize, good.end());
  CodecErrorKind kind{};

  ContainerHeader more = h;  // header claims more points than Draco's stream holds
  more.point_count = h.point_count + 1;
  ASSERT_TRUE(decode_fails(rewrap(more, payload), &kind));
  EXPECT_EQ(kind, CodecErrorKind::kInvalidPayload);

  ContainerHeader extra = h;  // header announces an attribute the stream lacks
  extra.attribute_flags = 0;
  ASSERT_TRUE(decode_fails(rewrap(extra, payload), &kind));
  EXPECT_EQ(kind, CodecErrorKind::kInvalidPayload);

  ContainerHeader other = h;  // wrong method
  other.method = h.method == DracoMethod::kKdTree ? DracoMethod::kSequential : DracoMethod::kKdTree;
  ASSERT_TRUE(decode_fails(rewrap(other, payload), &kind));
  EXPECT_EQ(kind, CodecErrorKind::kInvalidPayload);
}

// Every byte of the Draco stream replaced by a few values, re-wrapped with a valid CRC so that the
// pre-check and Draco itself see it. Either it is refused with a CodecError or it decodes to a cloud
// that honours the header; nothing else is allowed.
TEST_P(CodecHostile, MutatedPayloadsBehindAValidCrc) {
  const Bytes good = small_encoding(GetParam());
  const ContainerHeader h = header_of(good);
  const Bytes payload(good.begin() + kContainerHeaderSize, good.end());
  int accepted = 0;
  for (std::size_t i = 0; i < payload.size(); ++i) {
    for (const std::uint8_t value : {0x00, 0x01, 0x7F, 0x80, 0xFF, static_cast<int>(payload[i] ^ 0x10)}) {
      Bytes p = payload;
      p[i] = value;
      try {
        const ThermalCloud c = decode(rewrap(h, p));
        ++accepted;
        ASSERT_EQ(c.size(), h.point_count);
        ASSERT_EQ(c.temperature_c.size(), h.point_count);
      } catch (const CodecError&) {
      }
    }
  }
  // Mutating quantised data inside the stream can yield another valid cloud; the test is about not crashing.
  RecordProperty("accepted_mutations", accepted);
}

TEST_P(CodecHostile, TruncatedDracoStreamBehindAValidCrc) {
  const Bytes good = small_encoding(GetParam());
  const ContainerHeader h = header_of(good);
  const Bytes payload(good.begin() + kContainerHeaderSize, good.end());
  for (std::size_t n = 1; n < payload.size(); ++n) {
    CodecErrorKind kind{};
    ASSERT_TRUE(
        decode_fails(rewrap(h, Bytes(payload.begin(), payload.begin() + static_cast<long>(n))), &kind))
        << "Draco stream cut to " << n << " bytes decoded";
    ASSERT_EQ(kind, CodecErrorKind::kInvalidPayload);
  }
}

TEST(CodecHostileInput, RandomBytes) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(0, 600);
  for (int trial = 0; trial < 3000; ++trial) {
    Bytes b(length(rng));
    for (auto& v : b) v = static_cast<std::uint8_t>(byte(rng));
    if (trial % 2 == 1 && b.size() >= 4) std::copy(kContainerMagic.begin(), kContainerMagic.end(), b.begin());
    ASSERT_TRUE(decode_fails(b)) << "trial " << trial;
  }
}

TEST(CodecHostileInput, RandomPayloadsBehindAValidCrc) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 3000; ++trial) {
    Bytes p(1 + trial % 300);
    for (auto& v : p) v = static_cast<std::uint8_t>(byte(rng));
    if (trial % 3 != 0 && p.size() >= 11) {
      // Give it a plausible Draco header so the walk goes deeper.
      const std::uint8_t draco[] = {'D', 'R', 'A', 'C', 'O', 2, 3, 0, static_cast<std::uint8_t>(trial % 2),
                                    0,   0};
      std::copy(std::begin(draco), std::end(draco), p.begin());
    }
    ContainerHeader h;
    h.method = trial % 2 ? DracoMethod::kKdTree : DracoMethod::kSequential;
    h.point_count = 1 + static_cast<std::uint32_t>(trial % 50);
    h.attribute_flags = static_cast<std::uint16_t>(trial % 8);
    CodecErrorKind kind{};
    ASSERT_TRUE(decode_fails(rewrap(h, p), &kind)) << "trial " << trial;
    ASSERT_EQ(kind, CodecErrorKind::kInvalidPayload) << "trial " << trial;
  }
}

TEST(CodecHostileInput, WrongMagicAndVersion) {
  Bytes b = small_encoding(false);
  CodecErrorKind kind{};
  Bytes m = b;
  m[3] = 'X';
  ASSERT_TRUE(decode_fails(m, &kind));
  EXPECT_EQ(kind, CodecErrorKind::kBadMagic);
  const Bytes draco_alone(b.begin() + kContainerHeaderSize, b.end());  // a bare Draco file is not ours
  ASSERT_TRUE(decode_fails(draco_alone, &kind));
  EXPECT_EQ(kind, CodecErrorKind::kBadMagic);
  Bytes v = b;
  v[4] = 9;
  ASSERT_TRUE(decode_fails(v, &kind));
  EXPECT_EQ(kind, CodecErrorKind::kUnsupportedVersion);
}

TEST(CodecHostileInput, HugeClaimedPointCount) {
  const Bytes good = small_encoding(false);
  const Bytes payload(good.begin() + kContainerHeaderSize, good.end());
  ContainerHeader h = header_of(good);
  CodecErrorKind kind{};
  h.point_count = 0xFFFFFFFFu;
  ASSERT_TRUE(decode_fails(rewrap(h, payload), &kind));
  EXPECT_EQ(kind, CodecErrorKind::kLimitExceeded);
  h.point_count = 2'000'000'000u;
  DecodeOptions generous;
  generous.max_point_count = 0xFFFFFFFFu;
  // Past our limit the Draco pre-check still refuses: the stream holds 40 points, not 2e9.
  ASSERT_TRUE(decode_fails(rewrap(h, payload), &kind, generous));
  EXPECT_EQ(kind, CodecErrorKind::kInvalidPayload);
  DecodeOptions tight;
  tight.max_point_count = 39;
  ASSERT_TRUE(decode_fails(good, &kind, tight));
  EXPECT_EQ(kind, CodecErrorKind::kLimitExceeded);
}

TEST(CodecHostileInput, ForgedDracoPointCountIsRefusedBeforeDraco) {
  // Stream and header agree on 2e9 points; fed such a stream directly, Draco 1.5.5 tries to allocate 8 GB.
  const Bytes good = small_encoding(false);
  Bytes payload(good.begin() + kContainerHeaderSize, good.end());
  const std::uint32_t forged = 2'000'000'000u;
  for (int i = 0; i < 4; ++i)
    payload[11 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(forged >> (8 * i));
  ContainerHeader h = header_of(good);
  h.point_count = forged;
  DecodeOptions generous;
  generous.max_point_count = 0xFFFFFFFFu;
  CodecErrorKind kind{};
  ASSERT_TRUE(decode_fails(rewrap(h, payload), &kind, generous));
  EXPECT_EQ(kind, CodecErrorKind::kInvalidPayload);
}

TEST(CodecHostileInput, ForgedKdTreeBlockIsRefusedBeforeDraco) {
  // A kd-tree block claiming 2^32 - 1 points with bit length 0: Draco 1.5.5 spends ~20 s emitting them.
  const Bytes good = small_encoding(false);
  Bytes payload(good.begin() + kContainerHeaderSize, good.end());
  // Draco header 11, num_points 4, decoder count 1, attribute count 1, 4 descriptors of 5, level 1.
  const std::size_t bit_length_at = 11 + 4 + 1 + 1 + 4 * 5 + 1;
  for (std::size_t i = 0; i < 4; ++i) {
    payload[bit_length_at + i] = 0;
    payload[bit_length_at + 4 + i] = 0xFF;
  }
  CodecErrorKind kind{};
  ASSERT_TRUE(decode_fails(rewrap(header_of(good), payload), &kind));
  EXPECT_EQ(kind, CodecErrorKind::kInvalidPayload);
}

TEST(CodecHostileInput, TrailingBytes) {
  Bytes b = small_encoding(true);
  b.push_back(0);
  CodecErrorKind kind{};
  ASSERT_TRUE(decode_fails(b, &kind));
  EXPECT_EQ(kind, CodecErrorKind::kCorrupt);
}

TEST(CodecHostileInput, BytesAfterTheDracoStream) {
  const Bytes good = small_encoding(false);
  Bytes payload(good.begin() + kContainerHeaderSize, good.end());
  payload.push_back(0);
  CodecErrorKind kind{};
  ASSERT_TRUE(decode_fails(rewrap(header_of(good), payload), &kind));
  EXPECT_EQ(kind, CodecErrorKind::kInvalidPayload);
}

TEST(CodecDracoStreamCheck, AcceptsWhatOurEncoderWrites) {
  for (const bool keep_order : {false, true}) {
    for (int mask = 0; mask < 8; ++mask) {
      const testing::WhichAttributes which{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
      EncodeOptions o;
      o.keep_order = keep_order;
      const Bytes b = encode(testing::random_cloud(20, 5, 3.0, which), o).bytes;
      EXPECT_NO_THROW(check_draco_stream(std::span(b).subspan(kContainerHeaderSize), header_of(b)))
          << "keep_order " << keep_order << " mask " << mask;
    }
  }
}

}  // namespace
}  // namespace thermolio::codec
