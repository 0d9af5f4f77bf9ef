// recover(): a crashed recording becomes a complete, indexed file that other readers can use directly.
#include <gtest/gtest.h>

#include "common/mcap/Opcode.hpp"
#include "common/mcap/Recovery.hpp"
#include "tests/unit/common/mcap/McapTestSupport.hpp"

namespace thermolio::mcap {
namespace {

TEST(Recovery, CrashedWriterFileKeepsEveryFlushedChunk) {
  for (Compression c : {Compression::None, Compression::Zstd, Compression::Lz4}) {
    SCOPED_TRACE(test::name_of(c));
    test::ScratchDir dir;
    const auto live = dir / "live.mcap";
    WriterOptions options;
    options.compression = c;
    options.fsync_on_chunk_close = false;
    McapWriter writer;
    writer.open(live, options);
    const auto ch1 = writer.add_channel(0, "/a", "x-raw");
    const auto ch2 = writer.add_channel(0, "/b", "x-raw");
    for (std::uint32_t i = 0; i < 250; ++i) {
      const ByteVector data = test::payload(ch1, i);
      writer.write_message(i % 2 ? ch1 : ch2, i, 1000 + i, 1000 + i, data);
      if (i % 30 == 29) writer.flush();
    }
    // The process dies here: what is on disk is everything up to the last flush.
    const Statistics on_disk = writer.written_statistics();
    const ByteVector crashed = test::read_file(live);
    EXPECT_EQ(crashed.size(), writer.bytes_written());
    const auto crashed_path = dir / "crashed.mcap";
    test::write_file(crashed_path, crashed);

    const auto fixed_path = dir / "fixed.mcap";
    const RecoveryReport report = recover(crashed_path, fixed_path);
    EXPECT_EQ(report.stop_reason, "") << "the crashed file ends in whole records";
    EXPECT_EQ(report.input_bytes_used, crashed.size());
    EXPECT_EQ(report.chunks, 8u);
    EXPECT_EQ(report.statistics.message_count, 240u);
    EXPECT_EQ(report.output_bytes, std::filesystem::file_size(fixed_path));
    EXPECT_FALSE(std::filesystem::exists(dir / "fixed.mcap.partial"));

    const McapReader fixed(fixed_path);
    ASSERT_TRUE(fixed.status().complete()) << fixed.status().summary_error << fixed.status().data_error;
    EXPECT_EQ(fixed.statistics().message_count, on_disk.message_count);
    EXPECT_EQ(fixed.statistics().channel_message_counts, on_disk.channel_message_counts);
    EXPECT_EQ(fixed.statistics().message_start_time_ns, on_disk.message_start_time_ns);
    EXPECT_EQ(fixed.statistics().message_end_time_ns, on_disk.message_end_time_ns);
    EXPECT_EQ(fixed.channels().size(), 2u);
    for (const auto& ci : fixed.chunk_indexes()) {
      EXPECT_EQ(ci.compression, compression_name(c));
      EXPECT_EQ(ci.message_index_offsets.size(), 2u);
    }
    const auto messages = test::read_all(fixed);
    ASSERT_EQ(messages.size(), 240u);
    EXPECT_EQ(messages.back().sequence, 239u);
    writer.close();
  }
}

TEST(Recovery, CompleteFileComesOutEquivalent) {
  test::ScratchDir dir;
  const auto path = dir / "ok.mcap";
  const test::Recording rec = test::write_recording(path, Compression::Zstd, 200, 50);
  const RecoveryReport report = recover(path, dir / "again.mcap");
  EXPECT_EQ(report.stop_reason, "");
  const McapReader a(path);
  const McapReader b(dir / "again.mcap");
  EXPECT_TRUE(b.status().complete());
  EXPECT_EQ(b.statistics().message_count, a.statistics().message_count);
  EXPECT_EQ(b.statistics().channel_message_counts, a.statistics().channel_message_counts);
  EXPECT_EQ(b.schemas().size(), 1u);
  EXPECT_EQ(b.header().library, a.header().library);
  // The data section is copied verbatim, so both files are byte-identical up to Data End.
  EXPECT_EQ(b.chunk_indexes().back().chunk_start_offset, a.chunk_indexes().back().chunk_start_offset);
  const auto back = test::read_all(b);
  ASSERT_EQ(back.size(), rec.messages.size());
  EXPECT_EQ(back[123].data, rec.messages[123].data);
}

TEST(Recovery, RefusesToOverwriteItsInput) {
  test::ScratchDir dir;
  const auto path = dir / "ok.mcap";
  test::write_recording(path, Compression::None, 10, 5);
  EXPECT_THROW(recover(path, path), McapError);
  EXPECT_EQ(McapReader(path).statistics().message_count, 10u);
}

TEST(Recovery, FileWithoutAHeaderHasNothingToRecover) {
  test::ScratchDir dir;
  const auto path = dir / "stub.mcap";
  test::write_file(path, ByteSpan(kMagic));
  EXPECT_THROW(recover(path, dir / "out.mcap"), McapError);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.mcap"));
}

}  // namespace
}  // namespace thermolio::mcap
