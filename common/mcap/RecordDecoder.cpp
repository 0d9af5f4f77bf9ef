#include "common/mcap/RecordDecoder.hpp"

#include "common/mcap/ByteReader.hpp"
#include "common/mcap/RecordFields.hpp"
#include "common/util/Crc32.hpp"

namespace thermolio::mcap {
Header parse_header(ByteSpan body) { return parse_record<Header>(body, "Header"); }

Footer parse_footer(ByteSpan body) { return parse_record<Footer>(body, "Footer"); }

Schema parse_schema(ByteSpan body) { return parse_record<Schema>(body, "Schema"); }

Channel parse_channel(ByteSpan body) { return parse_record<Channel>(body, "Channel"); }

MessageView parse_message(ByteSpan body) {
  ByteReader r(body, "Message");
  FieldReader io(r);
  MessageView m;
  fields(io, m);
  m.data = r.rest();
  return m;
}

MessageIndex parse_message_index(ByteSpan body) { return parse_record<MessageIndex>(body, "Message Index"); }

ChunkIndex parse_chunk_index(ByteSpan body) { return parse_record<ChunkIndex>(body, "Chunk Index"); }

Statistics parse_statistics(ByteSpan body) { return parse_record<Statistics>(body, "Statistics"); }

SummaryOffset parse_summary_offset(ByteSpan body) {
  return parse_record<SummaryOffset>(body, "Summary Offset");
}

std::uint32_t parse_data_end(ByteSpan body) {
  ByteReader r(body, "Data End");
  return r.u32();
}

ChunkView parse_chunk(ByteSpan body) {
  ByteReader r(body, "Chunk");
  FieldReader io(r);
  ChunkView c;
  fields(io, c.header);
  c.records = r.u64_prefixed_bytes();
  c.header.compressed_size = c.records.size();
  return c;
}

AttachmentIndex parse_attachment_for_index(ByteSpan body) {
  ByteReader r(body, "Attachment");
  AttachmentIndex a;
  a.log_time_ns = r.u64();
  a.create_time_ns = r.u64();
  a.name = r.string();
  a.media_type = r.string();
  a.data_size = r.u64_prefixed_bytes().size();
  const std::size_t covered = r.position();
  const std::uint32_t crc = r.u32();
  if (crc != 0 && crc != util::crc32(body.first(covered))) {
    throw FormatError("Attachment \"" + a.name + "\": CRC mismatch");
  }
  return a;
}

MetadataIndex parse_metadata_for_index(ByteSpan body) {
  ByteReader r(body, "Metadata");
  MetadataIndex m;
  m.name = r.string();
  StringMap metadata;  // checked, not kept
  FieldReader io(r);
  io(named(metadata, "Metadata"));
  return m;
}

}  // namespace thermolio::mcap
