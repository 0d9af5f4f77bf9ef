#include "common/mcap/RecordStream.hpp"

#include "common/mcap/ByteReader.hpp"
#include "common/mcap/McapError.hpp"
#include "common/mcap/Opcode.hpp"
#include "common/mcap/RecordDecoder.hpp"
#include "common/util/Crc32.hpp"

namespace thermolio::mcap {
namespace {

bool always_read(std::uint8_t op) {
  switch (static_cast<Opcode>(op)) {
    case Opcode::Chunk:
    case Opcode::Schema:
    case Opcode::Channel:
    case Opcode::Message:
    case Opcode::DataEnd:
    case Opcode::Footer:
      return true;
    default:
      return false;
  }
}

// Parses the records a consumer will parse again, so that a malformed one stops the stream here instead
// of throwing in the consumer.
void validate(std::uint8_t op, ByteSpan body) {
  switch (static_cast<Opcode>(op)) {
    case Opcode::Schema:
      (void)parse_schema(body);
      break;
    case Opcode::Channel:
      (void)parse_channel(body);
      break;
    case Opcode::Message:
      (void)parse_message(body);
      break;
    case Opcode::DataEnd:
      (void)parse_data_end(body);
      break;
    default:
      break;
  }
}

}  // namespace

RecordStream::RecordStream(const ByteSource& source, std::uint64_t begin, std::uint64_t end,
                           RecordStreamOptions options)
    : source_(source), pos_(begin), end_(std::min(end, source.size())), options_(options) {
  stop_.valid_end = begin;
}

void RecordStream::fail(std::uint64_t offset, const std::string& why) {
  stopped_ = true;
  in_chunk_ = false;
  stop_.error = source_.name().string() + ": offset " + std::to_string(offset) + ": " + why;
}

const DataRecord* RecordStream::next() {
  if (stopped_) return nullptr;
  if (in_chunk_) {
    if (const DataRecord* r = next_in_chunk()) return r;
  }
  if (pos_ >= end_) {
    stopped_ = true;
    return nullptr;
  }
  const std::uint64_t left = end_ - pos_;
  if (left < kRecordPrefixBytes) {
    fail(pos_, "incomplete record: " + std::to_string(left) + " bytes left, a record prefix needs 9");
    return nullptr;
  }
  const ByteSpan prefix = source_.read(pos_, kRecordPrefixBytes, scratch_);
  const auto op = static_cast<std::uint8_t>(prefix[0]);
  const std::uint64_t length = load_u64_le(prefix.subspan(1));
  if (op == 0) {
    fail(pos_, "invalid opcode 0x00 (zero-filled or overwritten data)");
    return nullptr;
  }
  if (length > left - kRecordPrefixBytes) {
    fail(pos_, "incomplete " + std::string(opcode_name(op)) + " record: content length " +
                   std::to_string(length) + " but only " + std::to_string(left - kRecordPrefixBytes) +
                   " bytes left");
    return nullptr;
  }
  const std::uint64_t record_offset = pos_;
  current_ = DataRecord{};
  current_.opcode = op;
  current_.offset = record_offset;
  current_.length = length;
  if (always_read(op) || options_.read_bodies.test(op)) {
    if (length > options_.max_record_bytes) {
      // Bounded by the file size already, but a corrupt length in a large file must not make us
      // allocate gigabytes.
      fail(pos_, std::string(opcode_name(op)) + " record of " + std::to_string(length) +
                     " bytes exceeds the reader's limit of " + std::to_string(options_.max_record_bytes));
      return nullptr;
    }
    current_.body =
        source_.read(record_offset + kRecordPrefixBytes, static_cast<std::size_t>(length), scratch_);
  }
  try {
    if (op == static_cast<std::uint8_t>(Opcode::Chunk)) {
      if (!load_chunk(record_offset, current_.body)) return nullptr;
      current_.chunk_records = chunk_records_;
    } else {
      validate(op, current_.body);
    }
  } catch (const FormatError& e) {
    fail(record_offset, e.what());
    return nullptr;
  }
  pos_ = record_offset + kRecordPrefixBytes + length;
  stop_.valid_end = pos_;
  if (op == static_cast<std::uint8_t>(Opcode::DataEnd) || op == static_cast<std::uint8_t>(Opcode::Footer)) {
    // The data section is over. A Footer here means a file written without Data End: stop before it.
    if (op == static_cast<std::uint8_t>(Opcode::Footer)) stop_.valid_end = record_offset;
    stop_.data_end_found = true;
    stopped_ = true;
  }
  return &current_;
}

bool RecordStream::load_chunk(std::uint64_t record_offset, ByteSpan body) {
  const ChunkView chunk = parse_chunk(body);
  decompressor_.decompress(chunk.header.compression, chunk.records, chunk.header.uncompressed_size,
                           options_.max_chunk_bytes, chunk_buffer_);
  if (options_.verify_crcs && chunk.header.uncompressed_crc != 0) {
    const std::uint32_t crc = util::crc32(chunk_buffer_);
    if (crc != chunk.header.uncompressed_crc) {
      fail(record_offset, "Chunk CRC mismatch: records have CRC " + std::to_string(crc) + ", chunk says " +
                              std::to_string(chunk.header.uncompressed_crc));
      return false;
    }
  }
  // Check the framing of every inner record before yielding any, so a chunk is all or nothing.
  const ByteSpan records(chunk_buffer_);
  std::size_t at = 0;
  while (at < records.size()) {
    if (records.size() - at < kRecordPrefixBytes) {
      throw FormatError("Chunk records: incomplete record prefix at byte " + std::to_string(at));
    }
    const auto op = static_cast<std::uint8_t>(records[at]);
    const std::uint64_t length = load_u64_le(records.subspan(at + 1));
    if (length > records.size() - at - kRecordPrefixBytes) {
      throw FormatError("Chunk records: " + std::string(opcode_name(op)) + " record at byte " +
                        std::to_string(at) + " overruns the chunk");
    }
    if (op == static_cast<std::uint8_t>(Opcode::Chunk)) {
      // A chunk holds Schema, Channel and Message records (MCAP spec); consumers that see a Chunk parse it
      // as a chunk of the file, so a nested one is refused here like any other malformed record.
      throw FormatError("Chunk records: a Chunk record at byte " + std::to_string(at) +
                        " (chunks do not nest)");
    }
    const ByteSpan inner = records.subspan(at + kRecordPrefixBytes, static_cast<std::size_t>(length));
    try {
      validate(op, inner);
    } catch (const FormatError& e) {
      throw FormatError(std::string("inside Chunk at byte ") + std::to_string(at) + ": " + e.what());
    }
    at += kRecordPrefixBytes + static_cast<std::size_t>(length);
  }
  chunk_records_ = records;
  chunk_pos_ = 0;
  in_chunk_ = true;
  return true;
}

const DataRecord* RecordStream::next_in_chunk() {
  const std::uint64_t chunk_offset = current_.offset;  // the Chunk record, or a record inside it
  if (chunk_pos_ >= chunk_records_.size()) {
    in_chunk_ = false;
    return nullptr;
  }
  const auto op = static_cast<std::uint8_t>(chunk_records_[chunk_pos_]);
  const std::uint64_t length = load_u64_le(chunk_records_.subspan(chunk_pos_ + 1));
  DataRecord r;
  r.opcode = op;
  r.offset = chunk_offset;
  r.length = length;
  r.in_chunk = true;
  r.offset_in_chunk = chunk_pos_;
  r.body = chunk_records_.subspan(chunk_pos_ + kRecordPrefixBytes, static_cast<std::size_t>(length));
  chunk_pos_ += kRecordPrefixBytes + static_cast<std::size_t>(length);
  current_ = r;
  return &current_;
}

}  // namespace thermolio::mcap
