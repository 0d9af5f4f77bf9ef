// A file cut off anywhere (crash, power loss) reads as exactly the messages of its whole chunks, and
// recover() turns it into a complete, indexed file with the same messages.
#include <gtest/gtest.h>

#include "common/mcap/Recovery.hpp"
#include "tests/unit/common/mcap/McapTestSupport.hpp"

namespace thermolio::mcap {
namespace {

// Messages of the chunks that lie wholly within the first `cut` bytes (chunks in file order).
std::size_t expected_messages(const std::vector<ChunkIndex>& chunks, std::uint32_t per_chunk,
                              std::size_t total, std::uint64_t cut) {
  std::size_t n = 0;
  for (const auto& c : chunks) {
    if (c.chunk_start_offset + c.chunk_length <= cut) n += per_chunk;
  }
  return std::min(n, total);
}

class Truncation : public ::testing::TestWithParam<Compression> {};

TEST_P(Truncation, EveryCutReadsTheMessagesOfWholeChunks) {
  test::ScratchDir dir;
  const auto path = dir / "full.mcap";
  const test::Recording rec = test::write_recording(path, GetParam(), 600, 20);
  const ByteVector bytes = test::read_file(path);
  const McapReader full(path);
  ASSERT_EQ(full.chunk_indexes().size(), 30u);

  std::size_t cuts = 0;
  for (std::uint64_t cut = 997; cut < bytes.size(); cut += 997, ++cuts) {
    SCOPED_TRACE("cut at " + std::to_string(cut) + " of " + std::to_string(bytes.size()));
    const std::size_t expected = expected_messages(full.chunk_indexes(), 20, rec.messages.size(), cut);
    std::optional<McapReader> reader;
    ASSERT_NO_THROW(reader.emplace(std::make_shared<MemoryByteSource>(ByteSpan(bytes).first(cut))));
    EXPECT_FALSE(reader->status().footer_valid);
    EXPECT_TRUE(reader->status().linear_scan);
    EXPECT_LE(reader->status().valid_data_bytes, cut);
    EXPECT_EQ(reader->statistics().message_count, expected);
    EXPECT_EQ(reader->channels().size(), 2u);

    std::string error;
    const auto back = test::read_all(*reader, &error);
    EXPECT_EQ(error, "") << "iteration stops where the scan found the good data to end";
    ASSERT_EQ(back.size(), expected);
    for (std::size_t i = 0; i < back.size(); ++i) {
      ASSERT_EQ(back[i].sequence, rec.messages[i].sequence);
      ASSERT_EQ(back[i].data, rec.messages[i].data);
    }

    const auto cut_path = dir / "cut.mcap";
    const auto fixed_path = dir / "fixed.mcap";
    test::write_file(cut_path, ByteSpan(bytes).first(cut));
    const RecoveryReport report = recover(cut_path, fixed_path);
    EXPECT_EQ(report.statistics.message_count, expected);
    EXPECT_EQ(report.input_bytes_used, reader->status().valid_data_bytes);
    const McapReader fixed(fixed_path);
    EXPECT_TRUE(fixed.status().complete()) << fixed.status().summary_error << fixed.status().data_error;
    EXPECT_FALSE(fixed.status().linear_scan);
    EXPECT_EQ(fixed.statistics().message_count, expected);
    EXPECT_EQ(fixed.statistics().channel_message_counts, reader->statistics().channel_message_counts);
    EXPECT_EQ(fixed.statistics().chunk_count, reader->statistics().chunk_count);
    EXPECT_EQ(test::read_all(fixed).size(), expected);
  }
  EXPECT_GT(cuts, 10u);
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, Truncation,
                         ::testing::Values(Compression::None, Compression::Zstd, Compression::Lz4),
                         [](const auto& p) { return std::string(test::name_of(p.param)); });

TEST(Truncation, EveryByteOfASmallFile) {
  test::ScratchDir dir;
  const auto path = dir / "small.mcap";
  const test::Recording rec = test::write_recording(path, Compression::Zstd, 20, 5);
  const ByteVector bytes = test::read_file(path);
  const McapReader full(path);
  for (std::uint64_t cut = 0; cut < bytes.size(); ++cut) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    const auto source = std::make_shared<MemoryByteSource>(ByteSpan(bytes).first(cut));
    if (cut < 8) {
      EXPECT_THROW(McapReader{source}, McapError) << "no magic: not an MCAP file";
      continue;
    }
    const McapReader reader(source);
    const std::size_t expected = expected_messages(full.chunk_indexes(), 5, rec.messages.size(), cut);
    EXPECT_EQ(reader.statistics().message_count, expected);
    EXPECT_EQ(test::read_all(reader).size(), expected);
  }
}

}  // namespace
}  // namespace thermolio::mcap
