// The versioned, checksummed header around Draco's stream (CloudContainer.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "common/codec/CloudAttributes.hpp"
#include "common/codec/CloudContainer.hpp"
#include "common/codec/CodecError.hpp"

namespace thermolio::codec {
namespace {

CodecErrorKind kind_of_failure(std::span<const std::uint8_t> bytes, const DecodeOptions& options = {}) {
  try {
    read_container_header(bytes, options);
  } catch (const CodecError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "read_container_header accepted the bytes";
  return CodecErrorKind::kDracoFailure;
}

TEST(CodecContainer, RoundTripsEveryField) {
  const std::vector<std::uint8_t> payload{1, 2, 3, 4, 5};
  ContainerHeader in;
  in.attribute_flags =
      spec_of(CloudAttribute::kTemperature).header_flag | spec_of(CloudAttribute::kTime).header_flag;
  in.method = DracoMethod::kSequential;
  in.point_count = 7;
  const std::vector<std::uint8_t> bytes = write_container(in, payload);
  ASSERT_EQ(bytes.size(), kContainerHeaderSize + payload.size());
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "TLCD");
  const ContainerHeader out = read_container_header(bytes, {});
  EXPECT_EQ(out.attribute_flags, in.attribute_flags);
  EXPECT_EQ(out.method, DracoMethod::kSequential);
  EXPECT_EQ(out.point_count, 7u);
  EXPECT_EQ(out.payload_length, payload.size());
}

TEST(CodecContainer, LittleEndianLayoutIsStable) {
  // Pinned bytes: the layout is a wire format, a change here breaks every reader in the field.
  ContainerHeader h;
  h.attribute_flags = 0x7;
  h.method = DracoMethod::kKdTree;
  h.point_count = 0x01020304;
  const std::vector<std::uint8_t> payload{0xAA};
  const std::vector<std::uint8_t> b = write_container(h, payload);
  const std::vector<std::uint8_t> expected_prefix{'T', 'L', 'C', 'D', 1, 0, 0x07, 0x01,
                                                  4,   3,   2,   1,   1, 0, 0,    0};
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 16), expected_prefix);
  const std::uint32_t crc = b[16] | (b[17] << 8) | (b[18] << 16) | (static_cast<std::uint32_t>(b[19]) << 24);
  EXPECT_EQ(crc, container_crc32(std::span(b.data(), 16), payload));
}

TEST(CodecContainer, RejectsWithTheRightKind) {
  ContainerHeader h;
  h.point_count = 3;
  const std::vector<std::uint8_t> payload(10, 0x55);
  const std::vector<std::uint8_t> good = write_container(h, payload);

  EXPECT_EQ(kind_of_failure({}), CodecErrorKind::kTruncated);
  EXPECT_EQ(kind_of_failure(std::span(good).first(10)), CodecErrorKind::kTruncated);
  EXPECT_EQ(kind_of_failure(std::span(good).first(good.size() - 1)), CodecErrorKind::kTruncated);

  std::vector<std::uint8_t> b = good;
  b[0] = 'X';
  EXPECT_EQ(kind_of_failure(b), CodecErrorKind::kBadMagic);
  const std::vector<std::uint8_t> foreign{'P', 'K'};
  EXPECT_EQ(kind_of_failure(foreign), CodecErrorKind::kBadMagic);

  b = good;
  b[4] = 2;
  EXPECT_EQ(kind_of_failure(b), CodecErrorKind::kUnsupportedVersion);

  b = good;
  b[7] |= 0x40;  // unknown flag bit
  EXPECT_EQ(kind_of_failure(b), CodecErrorKind::kCorrupt);

  b = good;
  b.push_back(0);
  EXPECT_EQ(kind_of_failure(b), CodecErrorKind::kCorrupt);

  b = good;
  b[25] ^= 0x01;
  EXPECT_EQ(kind_of_failure(b), CodecErrorKind::kCorrupt);
}

TEST(CodecContainer, HugePointCountIsRefusedBeforeAnythingIsAllocated) {
  ContainerHeader h;
  h.point_count = 0xFFFFFFFFu;
  const std::vector<std::uint8_t> bytes = write_container(h, std::vector<std::uint8_t>(16, 0));
  EXPECT_EQ(kind_of_failure(bytes), CodecErrorKind::kLimitExceeded);

  h.point_count = 1000;
  const std::vector<std::uint8_t> small = write_container(h, std::vector<std::uint8_t>(16, 0));
  DecodeOptions tight;
  tight.max_point_count = 999;
  EXPECT_EQ(kind_of_failure(small, tight), CodecErrorKind::kLimitExceeded);
}

TEST(CodecContainer, EmptyCloudHasEmptyPayloadAndOnlyIt) {
  ContainerHeader h;
  h.point_count = 0;
  EXPECT_NO_THROW(read_container_header(write_container(h, {}), {}));
  EXPECT_EQ(kind_of_failure(write_container(h, std::vector<std::uint8_t>{1})), CodecErrorKind::kCorrupt);
  h.point_count = 5;
  EXPECT_EQ(kind_of_failure(write_container(h, {})), CodecErrorKind::kCorrupt);
}

TEST(CodecContainer, ErrorMessageNamesTheProblem) {
  ContainerHeader h;
  h.point_count = 2;
  std::vector<std::uint8_t> b = write_container(h, std::vector<std::uint8_t>(8, 1));
  b[21] ^= 0x80;
  try {
    read_container_header(b, {});
    FAIL();
  } catch (const CodecError& e) {
    EXPECT_NE(std::string(e.what()).find("CRC-32"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace thermolio::codec
