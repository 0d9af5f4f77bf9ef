// Codecs and record encoding against known values and each other.
#include <gtest/gtest.h>

#include <string_view>

#include "common/mcap/ByteReader.hpp"
#include "common/mcap/Compressor.hpp"
#include "common/mcap/Decompressor.hpp"
#include "common/mcap/RecordDecoder.hpp"
#include "common/mcap/RecordEncoder.hpp"
#include "tests/unit/common/mcap/McapTestSupport.hpp"

namespace thermolio::mcap {
namespace {

ByteSpan bytes_of(std::string_view s) { return std::as_bytes(std::span(s.data(), s.size())); }
ByteVector to_vector(ByteSpan s) { return ByteVector(s.begin(), s.end()); }

class CodecTest : public ::testing::TestWithParam<Compression> {};

TEST_P(CodecTest, RoundTripsIncludingEmptyInput) {
  Compressor compressor(GetParam(), 1);
  Decompressor decompressor;
  for (std::size_t size : {0u, 1u, 1000u, 300000u}) {
    const ByteVector data = test::payload(2, static_cast<std::uint32_t>(size), size);
    const ByteVector packed = to_vector(compressor.compress(data));
    ByteVector unpacked;
    decompressor.decompress(compression_name(GetParam()), packed, data.size(), 1 << 30, unpacked);
    EXPECT_EQ(unpacked, data) << "size " << size;
  }
}

TEST_P(CodecTest, RejectsAWrongDeclaredSize) {
  Compressor compressor(GetParam(), 1);
  Decompressor decompressor;
  const ByteVector data = test::payload(3, 1, 10000);
  const ByteVector packed = to_vector(compressor.compress(data));
  ByteVector out;
  EXPECT_THROW(decompressor.decompress(compression_name(GetParam()), packed, data.size() - 1, 1 << 30, out),
               FormatError);
  EXPECT_THROW(decompressor.decompress(compression_name(GetParam()), packed, data.size() + 1, 1 << 30, out),
               FormatError);
  // The context must be usable again after an error.
  decompressor.decompress(compression_name(GetParam()), packed, data.size(), 1 << 30, out);
  EXPECT_EQ(out, data);
}

TEST_P(CodecTest, RejectsTruncatedAndGarbageInput) {
  if (GetParam() == Compression::None) GTEST_SKIP() << "uncompressed chunks have nothing to decode";
  Compressor compressor(GetParam(), 1);
  Decompressor decompressor;
  const ByteVector data = test::payload(4, 2, 20000);
  const ByteVector packed = to_vector(compressor.compress(data));
  ByteVector out;
  for (std::size_t keep : {std::size_t{0}, std::size_t{3}, packed.size() / 2, packed.size() - 1}) {
    EXPECT_THROW(decompressor.decompress(compression_name(GetParam()), ByteSpan(packed).first(keep),
                                         data.size(), 1 << 30, out),
                 FormatError)
        << "kept " << keep;
  }
  ByteVector garbage = test::payload(5, 3, 500);
  EXPECT_THROW(decompressor.decompress(compression_name(GetParam()), garbage, 1000, 1 << 30, out),
               FormatError);
}

TEST_P(CodecTest, RefusesChunksLargerThanTheLimit) {
  Compressor compressor(GetParam(), 1);
  Decompressor decompressor;
  const ByteVector data(100000, std::byte{7});
  const ByteVector packed = to_vector(compressor.compress(data));
  ByteVector out;
  EXPECT_THROW(decompressor.decompress(compression_name(GetParam()), packed, data.size(), 99999, out),
               FormatError);
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, CodecTest,
                         ::testing::Values(Compression::None, Compression::Zstd, Compression::Lz4),
                         [](const auto& p) { return std::string(test::name_of(p.param)); });

TEST(Decompressor, RejectsUnknownCompression) {
  Decompressor decompressor;
  ByteVector out;
  EXPECT_THROW(decompressor.decompress("bz2", bytes_of("xx"), 2, 100, out), FormatError);
}

TEST(Records, ChannelAndChunkIndexRoundTrip) {
  Channel c{7, 3, "/lidar/points", "cdr", {{"qos", "reliable"}, {"frame", "lidar"}}};
  ByteVector buf;
  append_channel(buf, c);
  ASSERT_EQ(static_cast<std::uint8_t>(buf[0]), 0x04);
  const Channel back = parse_channel(ByteSpan(buf).subspan(9));
  EXPECT_EQ(back.id, 7);
  EXPECT_EQ(back.schema_id, 3);
  EXPECT_EQ(back.topic, "/lidar/points");
  EXPECT_EQ(back.metadata, c.metadata);

  ChunkIndex ci;
  ci.message_start_time_ns = 5;
  ci.message_end_time_ns = 9;
  ci.chunk_start_offset = 100;
  ci.chunk_length = 50;
  ci.message_index_offsets = {{1, 150}, {2, 170}};
  ci.message_index_length = 40;
  ci.compression = "zstd";
  ci.compressed_size = 20;
  ci.uncompressed_size = 30;
  buf.clear();
  append_chunk_index(buf, ci);
  const ChunkIndex ci2 = parse_chunk_index(ByteSpan(buf).subspan(9));
  EXPECT_EQ(ci2.message_index_offsets, ci.message_index_offsets);
  EXPECT_EQ(ci2.compression, "zstd");
  EXPECT_EQ(ci2.uncompressed_size, 30u);
}

TEST(Records, HostileLengthsThrowFormatError) {
  ByteVector buf;
  append_channel(buf, Channel{1, 0, "/t", "json", {}});
  ByteVector body(buf.begin() + 9, buf.end());
  body[4] = std::byte{0xFF};  // topic length becomes huge
  EXPECT_THROW(parse_channel(body), FormatError);
  EXPECT_THROW(parse_message(ByteSpan(body).first(10)), FormatError);
}

}  // namespace
}  // namespace thermolio::mcap
