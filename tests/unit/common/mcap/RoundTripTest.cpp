// What McapWriter writes, McapReader reads back exactly, for every compression.
#include <gtest/gtest.h>

#include "tests/unit/common/mcap/McapTestSupport.hpp"

namespace thermolio::mcap {
namespace {

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, MessagesSchemasChannelsAndCountsSurvive) {
  test::ScratchDir dir;
  const auto path = dir / "run.mcap";
  const test::Recording rec = test::write_recording(path, GetParam(), 500, 40);

  const McapReader reader(path);
  EXPECT_TRUE(reader.status().complete()) << reader.status().summary_error << reader.status().data_error;
  EXPECT_TRUE(reader.status().summary_valid);
  EXPECT_FALSE(reader.status().linear_scan);
  EXPECT_EQ(reader.header().library, "thermolio-mcap 0.1");
  EXPECT_EQ(reader.header().profile, "");

  ASSERT_EQ(reader.schemas().size(), 1u);
  EXPECT_EQ(reader.schemas().at(1).name, "thermolio.ThermalFrame");
  EXPECT_EQ(reader.schemas().at(1).encoding, "jsonschema");
  ASSERT_EQ(reader.channels().size(), 2u);
  EXPECT_EQ(reader.channels().at(1).topic, "/thermal/frame");
  EXPECT_EQ(reader.channels().at(1).metadata.at("sensor"), "boson640");
  EXPECT_EQ(reader.channels().at(2).schema_id, 0);
  EXPECT_EQ(reader.channels().at(2).message_encoding, "x-thermolio-raw");

  const Statistics& s = reader.statistics();
  EXPECT_EQ(s.message_count, 500u);
  EXPECT_EQ(s.channel_message_counts.at(1), 167u);
  EXPECT_EQ(s.channel_message_counts.at(2), 333u);
  EXPECT_EQ(s.message_start_time_ns, rec.messages.front().log_time_ns);
  EXPECT_EQ(s.message_end_time_ns, rec.messages.back().log_time_ns);
  EXPECT_EQ(s.chunk_count, 13u);  // 12 flushes of 40 + the 20 left at close
  EXPECT_EQ(reader.chunk_indexes().size(), 13u);
  EXPECT_EQ(reader.chunk_indexes().front().compression, compression_name(GetParam()));

  std::string error;
  const auto back = test::read_all(reader, &error);
  EXPECT_EQ(error, "");
  ASSERT_EQ(back.size(), rec.messages.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].channel_id, rec.messages[i].channel_id);
    EXPECT_EQ(back[i].sequence, rec.messages[i].sequence);
    EXPECT_EQ(back[i].log_time_ns, rec.messages[i].log_time_ns);
    ASSERT_EQ(back[i].data, rec.messages[i].data) << "message " << i;
  }
}

TEST_P(RoundTrip, LinearScanAgreesWithTheSummary) {
  test::ScratchDir dir;
  const auto path = dir / "run.mcap";
  test::write_recording(path, GetParam(), 300, 25);
  const ByteVector bytes = test::read_file(path);
  // Cut off the footer's magic: the summary can no longer be trusted, so the reader scans.
  const McapReader scanned(std::make_shared<MemoryByteSource>(ByteSpan(bytes).first(bytes.size() - 1)));
  const McapReader indexed(path);
  EXPECT_TRUE(scanned.status().linear_scan);
  EXPECT_FALSE(scanned.status().footer_valid);
  EXPECT_TRUE(scanned.status().data_end_found);
  EXPECT_EQ(scanned.status().data_error, "");
  EXPECT_EQ(scanned.statistics().message_count, indexed.statistics().message_count);
  EXPECT_EQ(scanned.statistics().channel_message_counts, indexed.statistics().channel_message_counts);
  EXPECT_EQ(scanned.statistics().message_start_time_ns, indexed.statistics().message_start_time_ns);
  EXPECT_EQ(scanned.statistics().message_end_time_ns, indexed.statistics().message_end_time_ns);
  EXPECT_EQ(scanned.statistics().chunk_count, indexed.statistics().chunk_count);
  ASSERT_EQ(scanned.chunk_indexes().size(), indexed.chunk_indexes().size());
  for (std::size_t i = 0; i < scanned.chunk_indexes().size(); ++i) {
    EXPECT_EQ(scanned.chunk_indexes()[i].chunk_start_offset, indexed.chunk_indexes()[i].chunk_start_offset);
    EXPECT_EQ(scanned.chunk_indexes()[i].chunk_length, indexed.chunk_indexes()[i].chunk_length);
  }
  EXPECT_EQ(scanned.channels().size(), 2u);
  EXPECT_EQ(test::read_all(scanned).size(), 300u);
}

TEST_P(RoundTrip, ChunksCloseAtTheSizeTarget) {
  test::ScratchDir dir;
  const auto path = dir / "sized.mcap";
  WriterOptions options;
  options.compression = GetParam();
  options.chunk_size_bytes = 64 * 1024;
  options.fsync_on_chunk_close = false;
  McapWriter writer;
  writer.open(path, options);
  const auto ch = writer.add_channel(0, "/big", "x-raw");
  const ByteVector blob(10 * 1024, std::byte{42});
  for (std::uint32_t i = 0; i < 100; ++i) writer.write_message(ch, i, i, i, blob);
  // 100 x ~10 kB into 64 kB chunks: a chunk closes after every 7th message, 14 closed, 2 pending.
  EXPECT_EQ(writer.statistics().message_count, 100u);
  EXPECT_EQ(writer.written_statistics().message_count, 98u);
  EXPECT_GT(writer.pending_bytes(), 0u);
  writer.close();
  EXPECT_EQ(writer.bytes_written(), std::filesystem::file_size(path));
  const McapReader reader(path);
  EXPECT_EQ(reader.statistics().chunk_count, 15u);
  EXPECT_EQ(reader.statistics().message_count, 100u);
  for (const auto& c : reader.chunk_indexes()) EXPECT_LE(c.uncompressed_size, 64u * 1024 + 10 * 1024 + 64);
}

TEST_P(RoundTrip, EmptyFileIsValid) {
  test::ScratchDir dir;
  const auto path = dir / "empty.mcap";
  {
    McapWriter writer;
    WriterOptions options;
    options.compression = GetParam();
    options.profile = "x-thermolio";
    writer.open(path, options);
    writer.flush();  // nothing to flush: no empty chunk
    writer.close();
    writer.close();  // idempotent
  }
  const McapReader reader(path);
  EXPECT_TRUE(reader.status().complete());
  EXPECT_EQ(reader.header().profile, "x-thermolio");
  EXPECT_EQ(reader.statistics().message_count, 0u);
  EXPECT_EQ(reader.statistics().chunk_count, 0u);
  EXPECT_TRUE(test::read_all(reader).empty());
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, RoundTrip,
                         ::testing::Values(Compression::None, Compression::Zstd, Compression::Lz4),
                         [](const auto& p) { return std::string(test::name_of(p.param)); });

TEST(McapWriter, BytesWrittenTracksTheFileAfterEachFlush) {
  test::ScratchDir dir;
  const auto path = dir / "grow.mcap";
  McapWriter writer;
  WriterOptions options;
  options.fsync_on_chunk_close = false;
  writer.open(path, options);
  const auto ch = writer.add_channel(0, "/t", "x-raw");
  for (std::uint32_t i = 0; i < 5; ++i) {
    const ByteVector data = test::payload(ch, i, 2000);
    writer.write_message(ch, i, i, i, data);
    writer.flush();
    EXPECT_EQ(writer.bytes_written(), std::filesystem::file_size(path));
    EXPECT_EQ(writer.pending_bytes(), 0u);
  }
}

TEST(McapWriter, RejectsUnknownIds) {
  test::ScratchDir dir;
  McapWriter writer;
  writer.open(dir / "ids.mcap");
  EXPECT_THROW(writer.add_channel(9, "/t", "json"), std::invalid_argument);
  EXPECT_THROW(writer.write_message(1, 0, 0, 0, {}), std::invalid_argument);
  EXPECT_THROW(McapWriter().flush(), std::logic_error);
}

TEST(McapWriter, MovedWriterKeepsWriting) {
  test::ScratchDir dir;
  const auto path = dir / "moved.mcap";
  McapWriter a;
  a.open(path);
  const auto ch = a.add_channel(0, "/t", "x-raw");
  a.write_message(ch, 0, 1, 1, {});
  McapWriter b = std::move(a);
  b.write_message(ch, 1, 2, 2, {});
  b.close();
  EXPECT_EQ(McapReader(path).statistics().message_count, 2u);
}

}  // namespace
}  // namespace thermolio::mcap
