#include "common/mcap/McapReader.hpp"

#include <algorithm>
#include <optional>

#include "common/mcap/ByteReader.hpp"
#include "common/mcap/FileStart.hpp"
#include "common/mcap/McapError.hpp"
#include "common/mcap/Opcode.hpp"
#include "common/mcap/RecordDecoder.hpp"
#include "common/util/Crc32.hpp"

namespace thermolio::mcap {
namespace {

std::string at_offset(const ByteSource& source, std::uint64_t offset, const std::string& why) {
  return source.name().string() + ": offset " + std::to_string(offset) + ": " + why;
}

}  // namespace

MessageCursor::MessageCursor(std::shared_ptr<const ByteSource> source, std::uint64_t begin, std::uint64_t end,
                             const RecordStreamOptions& options)
    : source_(std::move(source)), stream_(*source_, begin, end, options) {}

const MessageView* MessageCursor::next() {
  while (const DataRecord* r = stream_.next()) {
    if (r->opcode == static_cast<std::uint8_t>(Opcode::Message)) {
      current_ = parse_message(r->body);  // RecordStream has validated it
      return &current_;
    }
  }
  return nullptr;
}

McapReader::McapReader(const std::filesystem::path& path, const ReaderOptions& options)
    : McapReader(std::make_shared<FileByteSource>(path), options) {}

McapReader::McapReader(std::shared_ptr<const ByteSource> source, const ReaderOptions& options)
    : source_(std::move(source)), options_(options) {
  status_.file_size = source_->size();
  read_header();
  if (data_start_ == 0) return;  // header unreadable: status_.data_error says why
  if (!read_summary() || status_.linear_scan) scan_data_section();
}

RecordStreamOptions McapReader::stream_options() const {
  RecordStreamOptions o;
  o.max_chunk_bytes = options_.max_chunk_bytes;
  o.max_record_bytes = options_.max_record_bytes;
  o.verify_crcs = options_.verify_crcs;
  return o;
}

void McapReader::read_header() {
  FileStart start = read_file_start(*source_);
  header_ = std::move(start.header);
  data_start_ = start.data_start;
  data_limit_ = status_.file_size;
  status_.linear_scan = true;  // until a summary says otherwise
  status_.valid_data_bytes = data_start_ == 0 ? kMagic.size() : data_start_;
  status_.data_error = std::move(start.error);
}

bool McapReader::read_summary() {
  const std::uint64_t size = status_.file_size;
  if (size < data_start_ + kFooterAndMagicBytes) return false;
  ByteVector scratch;
  const std::uint64_t footer_offset = size - kFooterAndMagicBytes;
  const ByteSpan tail = source_->read(footer_offset, kFooterAndMagicBytes, scratch);
  if (!std::ranges::equal(tail.subspan(kFooterAndMagicBytes - kMagic.size()), kMagic) ||
      static_cast<std::uint8_t>(tail[0]) != static_cast<std::uint8_t>(Opcode::Footer) ||
      load_u64_le(tail.subspan(1)) != kFooterContentBytes) {
    return false;  // no footer: a file that was not closed; nothing to report beyond the scan
  }
  status_.footer_valid = true;
  const Footer footer = parse_footer(tail.subspan(kRecordPrefixBytes, kFooterContentBytes));
  ByteVector footer_prefix(tail.begin(), tail.begin() + kRecordPrefixBytes + 16);
  data_limit_ = footer_offset;
  if (footer.summary_start == 0) return false;  // valid, but without a summary section

  const auto reject = [&](const std::string& why) {
    status_.summary_error = at_offset(*source_, footer.summary_start, "summary unusable: " + why);
    return false;
  };
  if (footer.summary_start < data_start_ || footer.summary_start > footer_offset) {
    return reject("summary_start " + std::to_string(footer.summary_start) + " lies outside the file's data");
  }
  if (footer.summary_offset_start != 0 &&
      (footer.summary_offset_start < footer.summary_start || footer.summary_offset_start > footer_offset)) {
    return reject("summary_offset_start " + std::to_string(footer.summary_offset_start) + " is out of range");
  }
  if (footer_offset - footer.summary_start > options_.max_record_bytes) {
    return reject("summary of " + std::to_string(footer_offset - footer.summary_start) +
                  " bytes exceeds the reader's limit");
  }
  const ByteSpan summary = source_->read(
      footer.summary_start, static_cast<std::size_t>(footer_offset - footer.summary_start), scratch);
  if (options_.verify_crcs && footer.summary_crc != 0) {
    util::Crc32 crc;
    crc.update(summary);
    crc.update(footer_prefix);
    if (crc.value() != footer.summary_crc) {
      return reject("summary CRC " + std::to_string(crc.value()) + " does not match the footer's " +
                    std::to_string(footer.summary_crc));
    }
  }
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<ChunkIndex> chunks;
  std::optional<Statistics> statistics;
  std::size_t at = 0;
  try {
    while (at < summary.size()) {
      if (summary.size() - at < kRecordPrefixBytes) throw FormatError("incomplete record prefix");
      const auto op = static_cast<Opcode>(summary[at]);
      const std::uint64_t length = load_u64_le(summary.subspan(at + 1));
      if (length > summary.size() - at - kRecordPrefixBytes) {
        throw FormatError(std::string(opcode_name(static_cast<std::uint8_t>(op))) + " record at offset " +
                          std::to_string(footer.summary_start + at) + " overruns the summary");
      }
      const ByteSpan body = summary.subspan(at + kRecordPrefixBytes, static_cast<std::size_t>(length));
      switch (op) {
        case Opcode::Schema: {
          Schema s = parse_schema(body);
          if (s.id != 0) schemas[s.id] = std::move(s);
          break;
        }
        case Opcode::Channel: {
          Channel c = parse_channel(body);
          channels[c.id] = std::move(c);
          break;
        }
        case Opcode::ChunkIndex:
          chunks.push_back(parse_chunk_index(body));
          break;
        case Opcode::Statistics:
          statistics = parse_statistics(body);
          break;
        default:  // Summary Offset, Attachment/Metadata Index, and records of later spec versions
          break;
      }
      at += kRecordPrefixBytes + static_cast<std::size_t>(length);
    }
  } catch (const FormatError& e) {
    return reject(e.what());
  }
  status_.summary_valid = true;
  schemas_ = std::move(schemas);
  channels_ = std::move(channels);
  chunk_indexes_ = std::move(chunks);
  data_limit_ = footer.summary_start;
  // Statistics without per-channel counts (allowed by the spec) cannot answer "how many on each topic".
  if (statistics && (statistics->message_count == 0 || !statistics->channel_message_counts.empty())) {
    statistics_ = std::move(*statistics);
    status_.linear_scan = false;
    status_.valid_data_bytes = footer.summary_start;
  }
  // Otherwise the counts still come from a scan (status_.linear_scan stays true).
  return true;
}

void McapReader::scan_data_section() {
  status_.linear_scan = true;
  RecordStream stream(*source_, data_start_, data_limit_, stream_options());
  Statistics stats;
  std::vector<ChunkIndex> chunks;
  while (const DataRecord* r = stream.next()) {
    switch (static_cast<Opcode>(r->opcode)) {
      case Opcode::Schema: {
        Schema s = parse_schema(r->body);
        if (s.id != 0) schemas_[s.id] = std::move(s);
        break;
      }
      case Opcode::Channel: {
        Channel c = parse_channel(r->body);
        channels_[c.id] = std::move(c);
        break;
      }
      case Opcode::Message: {
        const MessageView m = parse_message(r->body);
        stats.add_message(m.channel_id, m.log_time_ns);
        break;
      }
      case Opcode::Chunk: {
        const ChunkView c = parse_chunk(r->body);
        ChunkIndex index;
        index.message_start_time_ns = c.header.message_start_time_ns;
        index.message_end_time_ns = c.header.message_end_time_ns;
        index.chunk_start_offset = r->offset;
        index.chunk_length = kRecordPrefixBytes + r->length;
        index.compression = c.header.compression;
        index.compressed_size = c.header.compressed_size;
        index.uncompressed_size = c.header.uncompressed_size;
        chunks.push_back(std::move(index));
        break;
      }
      case Opcode::Attachment:
        if (!r->in_chunk) ++stats.attachment_count;
        break;
      case Opcode::Metadata:
        if (!r->in_chunk) ++stats.metadata_count;
        break;
      default:
        break;
    }
  }
  stats.schema_count = static_cast<std::uint16_t>(std::min<std::size_t>(schemas_.size(), 0xFFFF));
  stats.channel_count = static_cast<std::uint32_t>(channels_.size());
  stats.chunk_count = static_cast<std::uint32_t>(chunks.size());
  statistics_ = std::move(stats);
  if (!status_.summary_valid) chunk_indexes_ = std::move(chunks);
  const StreamStop& stop = stream.stop();
  status_.data_end_found = stop.data_end_found;
  status_.valid_data_bytes = stop.valid_end;
  status_.data_error = stop.error;
  data_limit_ = stop.valid_end;
}

MessageCursor McapReader::messages() const {
  // After a linear scan data_limit_ is where the good data ends, so iteration stops there without error.
  return MessageCursor(source_, data_start_, data_start_ == 0 ? 0 : data_limit_, stream_options());
}

}  // namespace thermolio::mcap
