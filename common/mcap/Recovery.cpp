#include "common/mcap/Recovery.hpp"

#include <cerrno>
#include <optional>
#include <set>
#include <system_error>

#include "common/mcap/ByteSource.hpp"
#include "common/mcap/ByteWriter.hpp"
#include "common/mcap/FileSink.hpp"
#include "common/mcap/FileStart.hpp"
#include "common/mcap/McapError.hpp"
#include "common/mcap/MessageIndexBuilder.hpp"
#include "common/mcap/Opcode.hpp"
#include "common/mcap/RecordDecoder.hpp"
#include "common/mcap/RecordEncoder.hpp"
#include "common/mcap/RecordStream.hpp"
#include "common/mcap/SummaryBuilder.hpp"

namespace thermolio::mcap {
namespace {

ByteVector record_prefix(std::uint8_t opcode, std::uint64_t length) {
  ByteVector prefix;
  ByteWriter w(prefix);
  w.u8(opcode);
  w.u64(length);
  return prefix;
}

// The chunk most recently copied, waiting for its inner records before its index can be written.
struct PendingChunk {
  ChunkIndex index;
  MessageIndexBuilder messages;
  Statistics statistics;
};

class Rewriter {
 public:
  Rewriter(FileSink& sink, SummaryBuilder& summary) : sink_(sink), summary_(summary) {}

  void top_level(const DataRecord& r) {
    finish_chunk();
    const auto op = static_cast<Opcode>(r.opcode);
    switch (op) {
      case Opcode::Schema:
      case Opcode::Channel:
        schema_or_channel(r, /*copy=*/true);
        break;
      case Opcode::Message: {
        copy(r);
        const MessageView m = parse_message(r.body);
        summary_.add_message(m.channel_id, m.log_time_ns);
        break;
      }
      case Opcode::Chunk:
        start_chunk(r);
        break;
      case Opcode::Attachment:
        summary_.add_attachment(copy_indexed(r, parse_attachment_for_index(r.body)));
        break;
      case Opcode::Metadata:
        summary_.add_metadata(copy_indexed(r, parse_metadata_for_index(r.body)));
        break;
      default:
        // Application-defined records (0x80+) are kept; Message Index records are rebuilt, and summary
        // records or Data End do not belong here.
        if (r.opcode >= 0x80) copy(r);
        break;
    }
  }

  void in_chunk(const DataRecord& r) {
    if (!pending_) return;
    switch (static_cast<Opcode>(r.opcode)) {
      case Opcode::Schema:
      case Opcode::Channel:
        schema_or_channel(r, /*copy=*/false);  // already in the file, inside the copied chunk
        break;
      case Opcode::Message: {
        const MessageView m = parse_message(r.body);
        pending_->messages.add(m.channel_id, m.log_time_ns, r.offset_in_chunk);
        pending_->statistics.add_message(m.channel_id, m.log_time_ns);
        break;
      }
      default:
        break;
    }
  }

  void finish_chunk() {
    if (!pending_) return;
    ByteVector indexes;
    pending_->messages.encode(indexes, sink_.offset(), pending_->index.message_index_offsets);
    pending_->index.message_index_length = indexes.size();
    sink_.write({indexes});
    summary_.add_chunk(pending_->index);
    summary_.add_messages(pending_->statistics);
    ++chunks_;
    pending_.reset();
  }

  std::uint64_t chunks() const { return chunks_; }

 private:
  void copy(const DataRecord& r) { sink_.write({record_prefix(r.opcode, r.length), r.body}); }

  // Copies a record that the summary indexes (an attachment, a metadata record): its index entry, with where
  // the copy lands in the output.
  template <typename Index>
  Index copy_indexed(const DataRecord& r, Index index) {
    index.offset = sink_.offset();
    index.length = kRecordPrefixBytes + r.length;
    copy(r);
    return index;
  }

  void schema_or_channel(const DataRecord& r, bool copy_record) {
    if (static_cast<Opcode>(r.opcode) == Opcode::Schema) {
      Schema s = parse_schema(r.body);
      if (s.id == 0 || summary_.schemas().count(s.id) != 0) return;  // invalid, or a repeat
      if (copy_record) copy(r);
      summary_.add_schema(s);
    } else {
      Channel c = parse_channel(r.body);
      if (summary_.channels().count(c.id) != 0) return;
      if (copy_record) copy(r);
      summary_.add_channel(c);
    }
  }

  void start_chunk(const DataRecord& r) {
    const ChunkView c = parse_chunk(r.body);
    pending_.emplace();
    ChunkIndex& index = pending_->index;
    index.message_start_time_ns = c.header.message_start_time_ns;
    index.message_end_time_ns = c.header.message_end_time_ns;
    index.chunk_start_offset = sink_.offset();
    index.chunk_length = kRecordPrefixBytes + r.length;
    index.compression = c.header.compression;
    index.compressed_size = c.header.compressed_size;
    index.uncompressed_size = c.header.uncompressed_size;
    copy(r);
  }

  FileSink& sink_;
  SummaryBuilder& summary_;
  std::optional<PendingChunk> pending_;
  std::uint64_t chunks_ = 0;
};

void write_recovered(const ByteSource& source, const FileStart& file_start, FileSink& sink,
                     const ReaderOptions& options, RecoveryReport& report) {
  ByteVector start(kMagic.begin(), kMagic.end());
  append_header(start, file_start.header);
  sink.write({start});

  SummaryBuilder summary;
  Rewriter rewriter(sink, summary);
  RecordStreamOptions stream_options;
  stream_options.max_chunk_bytes = options.max_chunk_bytes;
  stream_options.max_record_bytes = options.max_record_bytes;
  stream_options.verify_crcs = options.verify_crcs;
  stream_options.read_bodies.set(static_cast<std::uint8_t>(Opcode::Attachment));
  stream_options.read_bodies.set(static_cast<std::uint8_t>(Opcode::Metadata));
  for (std::size_t op = 0x80; op < 0x100; ++op) stream_options.read_bodies.set(op);

  // Walk to the end of the file even when a footer says where the data ends: the summary is rebuilt
  // anyway, and a file whose footer is fine but whose data is not gets the same treatment.
  RecordStream stream(source, file_start.data_start, source.size(), stream_options);
  while (const DataRecord* r = stream.next()) {
    if (r->in_chunk) {
      rewriter.in_chunk(*r);
    } else {
      rewriter.top_level(*r);
    }
  }
  rewriter.finish_chunk();
  const StreamStop& stop = stream.stop();
  report.input_bytes_used = stop.valid_end;
  report.stop_reason = stop.error;
  report.chunks = rewriter.chunks();

  sink.write({summary.encode_tail(sink.offset(), sink.crc())});
  sink.sync();
  report.output_bytes = sink.offset();
  sink.close();
  report.statistics = summary.statistics();
}

}  // namespace

RecoveryReport recover(const std::filesystem::path& in, const std::filesystem::path& out,
                       const ReaderOptions& options) {
  std::error_code ec;
  if (std::filesystem::equivalent(in, out, ec)) {
    throw McapError(out, "recovery output must not be the input file " + in.string());
  }
  const FileByteSource source(in);
  const FileStart file_start = read_file_start(source);
  if (file_start.data_start == 0) throw McapError(in, "nothing to recover: " + file_start.error);

  RecoveryReport report;
  report.input_bytes = source.size();
  const std::filesystem::path partial = out.string() + ".partial";
  FileSink sink = FileSink::create(partial);
  try {
    write_recovered(source, file_start, sink, options, report);
  } catch (...) {
    sink = FileSink();
    std::filesystem::remove(partial, ec);
    throw;
  }
  std::filesystem::rename(partial, out, ec);
  if (ec) throw McapError(out, "cannot rename " + partial.string() + " into place", ec.value());
  sink.sync_directory();
  return report;
}

}  // namespace thermolio::mcap
