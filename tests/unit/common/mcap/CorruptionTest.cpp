// Damaged bytes are detected and reported with the file and offset; they never crash the reader.
#include <gtest/gtest.h>

#include "common/mcap/Opcode.hpp"
#include "tests/unit/common/mcap/McapTestSupport.hpp"

namespace thermolio::mcap {
namespace {

// Flips one byte in the middle of the records of chunk `which` (uncompressed chunks: a message payload).
ByteVector corrupt_chunk(const std::filesystem::path& path, std::size_t which) {
  ByteVector bytes = test::read_file(path);
  const ChunkIndex c = McapReader(path).chunk_indexes().at(which);
  bytes.at(c.chunk_start_offset + c.chunk_length - c.compressed_size / 2) ^= std::byte{0x5A};
  return bytes;
}

TEST(Corruption, ChunkCrcMismatchStopsIterationOfACompleteFile) {
  test::ScratchDir dir;
  const auto path = dir / "run.mcap";
  test::write_recording(path, Compression::None, 100, 10);
  const ByteVector bytes = corrupt_chunk(path, 3);
  const McapReader reader(std::make_shared<MemoryByteSource>(bytes, path));
  EXPECT_TRUE(reader.status().summary_valid);  // the summary itself is intact
  std::string error;
  const auto back = test::read_all(reader, &error);
  EXPECT_EQ(back.size(), 30u) << "the three chunks before the damaged one";
  EXPECT_NE(error.find("CRC mismatch"), std::string::npos) << error;
  EXPECT_NE(error.find(path.string()), std::string::npos) << error;
  const std::uint64_t offset = McapReader(path).chunk_indexes()[3].chunk_start_offset;
  EXPECT_NE(error.find("offset " + std::to_string(offset)), std::string::npos) << error;
}

TEST(Corruption, LinearScanStopsAtTheDamagedChunk) {
  test::ScratchDir dir;
  const auto path = dir / "run.mcap";
  test::write_recording(path, Compression::None, 100, 10);
  ByteVector bytes = corrupt_chunk(path, 5);
  bytes.resize(bytes.size() - 20);  // and no footer: as after a crash
  const McapReader reader(std::make_shared<MemoryByteSource>(bytes, path));
  EXPECT_TRUE(reader.status().linear_scan);
  EXPECT_EQ(reader.statistics().message_count, 50u);
  EXPECT_NE(reader.status().data_error.find("CRC mismatch"), std::string::npos) << reader.status().data_error;
  EXPECT_EQ(reader.status().valid_data_bytes, McapReader(path).chunk_indexes()[5].chunk_start_offset);
}

// A chunk holds Schema, Channel and Message records. A Chunk record inside one (found by the fuzzer: the
// scan parsed it as a chunk of the file and threw out of the reader) is malformed data like any other.
TEST(Corruption, AChunkInsideAChunkStopsTheScanThere) {
  test::ScratchDir dir;
  const auto path = dir / "run.mcap";
  test::write_recording(path, Compression::None, 100, 10);
  ByteVector bytes = test::read_file(path);
  const ChunkIndex c = McapReader(path).chunk_indexes().at(5);
  // Uncompressed: the records field is the end of the record; its first record's opcode becomes Chunk.
  bytes.at(c.chunk_start_offset + c.chunk_length - c.compressed_size) = std::byte{0x06};
  bytes.resize(bytes.size() - 20);  // no footer: the reader scans the data section
  ReaderOptions options;
  options.verify_crcs = false;  // the chunk's CRC would stop it first
  const McapReader reader(std::make_shared<MemoryByteSource>(bytes, path), options);
  EXPECT_TRUE(reader.status().linear_scan);
  EXPECT_EQ(reader.statistics().message_count, 50u);
  EXPECT_NE(reader.status().data_error.find("chunks do not nest"), std::string::npos)
      << reader.status().data_error;
  EXPECT_NE(reader.status().data_error.find("offset " + std::to_string(c.chunk_start_offset)),
            std::string::npos)
      << reader.status().data_error;
  EXPECT_EQ(reader.status().valid_data_bytes, c.chunk_start_offset);
  EXPECT_EQ(test::read_all(reader).size(), 50u);
}

TEST(Corruption, DamagedCompressedChunkIsReportedNotThrown) {
  for (Compression c : {Compression::Zstd, Compression::Lz4}) {
    test::ScratchDir dir;
    const auto path = dir / "run.mcap";
    test::write_recording(path, c, 100, 10);
    ByteVector bytes = corrupt_chunk(path, 2);
    bytes.resize(bytes.size() - 1);
    const McapReader reader(std::make_shared<MemoryByteSource>(bytes, path));
    EXPECT_EQ(reader.statistics().message_count, 20u) << test::name_of(c);
    EXPECT_NE(reader.status().data_error, "") << test::name_of(c);
  }
}

TEST(Corruption, SummaryCrcMismatchFallsBackToScanning) {
  test::ScratchDir dir;
  const auto path = dir / "run.mcap";
  test::write_recording(path, Compression::Lz4, 100, 10);
  ByteVector bytes = test::read_file(path);
  bytes[bytes.size() - kFooterAndMagicBytes - 30] ^= std::byte{1};  // inside the summary
  const McapReader reader(std::make_shared<MemoryByteSource>(bytes, path));
  EXPECT_TRUE(reader.status().footer_valid);
  EXPECT_FALSE(reader.status().summary_valid);
  EXPECT_NE(reader.status().summary_error.find("summary CRC"), std::string::npos)
      << reader.status().summary_error;
  EXPECT_TRUE(reader.status().linear_scan);
  EXPECT_EQ(reader.statistics().message_count, 100u);
}

TEST(Corruption, ZeroFilledTailIsTheEndOfTheData) {
  test::ScratchDir dir;
  const auto path = dir / "run.mcap";
  test::write_recording(path, Compression::Zstd, 100, 10);
  ByteVector bytes = test::read_file(path);
  const ChunkIndex c = McapReader(path).chunk_indexes().at(7);
  // Power loss on ext4 can leave the allocated but unwritten tail as zeros.
  std::fill(bytes.begin() + static_cast<std::ptrdiff_t>(c.chunk_start_offset), bytes.end(), std::byte{0});
  const McapReader reader(std::make_shared<MemoryByteSource>(bytes, path));
  EXPECT_EQ(reader.statistics().message_count, 70u);
  EXPECT_NE(reader.status().data_error.find("opcode 0x00"), std::string::npos) << reader.status().data_error;
}

TEST(Corruption, OversizedRecordsAreRefusedNotAllocated) {
  test::ScratchDir dir;
  const auto path = dir / "run.mcap";
  test::write_recording(path, Compression::Zstd, 100, 10);
  ByteVector bytes = test::read_file(path);
  bytes.resize(bytes.size() - 1);  // force the linear scan
  ReaderOptions options;
  options.max_record_bytes = 1000;  // smaller than every chunk
  const McapReader reader(std::make_shared<MemoryByteSource>(bytes, path), options);
  EXPECT_EQ(reader.statistics().message_count, 0u);
  EXPECT_NE(reader.status().data_error.find("exceeds the reader's limit"), std::string::npos)
      << reader.status().data_error;
}

TEST(Corruption, NotMcapAtAll) {
  test::ScratchDir dir;
  const auto path = dir / "text.mcap";
  const std::string text = "hello, this is not an MCAP file at all";
  test::write_file(path, std::as_bytes(std::span(text.data(), text.size())));
  try {
    McapReader reader(path);
    FAIL() << "expected McapError";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("not an MCAP file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(McapReader(dir / "missing.mcap"), McapError);
}

}  // namespace
}  // namespace thermolio::mcap
