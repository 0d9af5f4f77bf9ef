#pragma once
// The chunk being filled: Message records appended to an uncompressed buffer, with their CRC, time range
// and message index kept up to date, then compressed and framed as one Chunk record followed by its
// Message Index records, ready to go to the file in a single write.
#include <cstdint>

#include "common/mcap/Compressor.hpp"
#include "common/mcap/MessageIndexBuilder.hpp"
#include "common/mcap/Records.hpp"
#include "common/util/Crc32.hpp"

namespace thermolio::mcap {

// A finished chunk: write prefix, records and message_indexes back to back.
struct EncodedChunk {
  ByteVector prefix;           // Chunk record up to and including the records length
  ByteSpan records;            // compressed (for None: the uncompressed buffer itself)
  ByteVector message_indexes;  // the Message Index records
  ChunkIndex index;            // its Chunk Index record for the summary
};

class ChunkBuilder {
 public:
  void add_message(const MessageView& message);

  bool empty() const { return message_count_ == 0; }
  std::uint64_t uncompressed_bytes() const { return records_.size(); }

  // Compresses and frames the chunk to be written at file offset chunk_offset. The result refers to
  // buffers of this builder and of the compressor: write it before add_message(), clear() or compressing
  // anything else.
  void finish(Compressor& compressor, std::uint64_t chunk_offset, EncodedChunk& out);
  void clear();

 private:
  ByteVector records_;
  util::Crc32 crc_;
  MessageIndexBuilder index_;
  std::uint64_t message_count_ = 0;
  std::uint64_t start_time_ns_ = 0;
  std::uint64_t end_time_ns_ = 0;
};

}  // namespace thermolio::mcap
