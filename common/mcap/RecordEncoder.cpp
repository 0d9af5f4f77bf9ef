#include "common/mcap/RecordEncoder.hpp"

#include "common/mcap/ByteWriter.hpp"
#include "common/mcap/Opcode.hpp"
#include "common/mcap/RecordFields.hpp"

namespace thermolio::mcap {

void append_header(ByteVector& out, const Header& header) { append_record(out, Opcode::Header, header); }

void append_footer(ByteVector& out, const Footer& footer) { append_record(out, Opcode::Footer, footer); }

void append_schema(ByteVector& out, const Schema& schema) { append_record(out, Opcode::Schema, schema); }

void append_channel(ByteVector& out, const Channel& channel) { append_record(out, Opcode::Channel, channel); }

void append_message(ByteVector& out, const MessageView& message) {
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(Opcode::Message));
  w.u64(message_record_bytes(message.data.size()) - kRecordPrefixBytes);
  FieldWriter io(w);
  fields(io, message);
  w.bytes(message.data);
}

void append_message_index(ByteVector& out, const MessageIndex& index) {
  append_record(out, Opcode::MessageIndex, index);
}

void append_chunk_index(ByteVector& out, const ChunkIndex& index) {
  append_record(out, Opcode::ChunkIndex, index);
}

void append_attachment_index(ByteVector& out, const AttachmentIndex& index) {
  append_record(out, Opcode::AttachmentIndex, index);
}

void append_metadata_index(ByteVector& out, const MetadataIndex& index) {
  append_record(out, Opcode::MetadataIndex, index);
}

void append_statistics(ByteVector& out, const Statistics& s) { append_record(out, Opcode::Statistics, s); }

void append_summary_offset(ByteVector& out, const SummaryOffset& offset) {
  append_record(out, Opcode::SummaryOffset, offset);
}

void append_data_end(ByteVector& out, std::uint32_t data_section_crc) {
  ByteWriter w(out);
  const auto rec = w.begin_record(Opcode::DataEnd);
  w.u32(data_section_crc);
  w.end_record(rec);
}

void append_chunk_prefix(ByteVector& out, const ChunkHeader& header) {
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(Opcode::Chunk));
  w.u64(8 + 8 + 8 + 4 + 4 + header.compression.size() + 8 + header.compressed_size);
  FieldWriter io(w);
  fields(io, header);
  w.u64(header.compressed_size);  // the records' length prefix; the caller appends the records
}

}  // namespace thermolio::mcap
