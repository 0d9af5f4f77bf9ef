#include "common/mcap/SummaryBuilder.hpp"

#include "common/mcap/Opcode.hpp"
#include "common/mcap/RecordEncoder.hpp"
#include "common/util/Crc32.hpp"

namespace thermolio::mcap {

void SummaryBuilder::add_schema(const Schema& schema) {
  schemas_[schema.id] = schema;
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
}

void SummaryBuilder::add_channel(const Channel& channel) {
  channels_[channel.id] = channel;
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
}

void SummaryBuilder::add_chunk(const ChunkIndex& index) {
  chunks_.push_back(index);
  statistics_.chunk_count = static_cast<std::uint32_t>(chunks_.size());
}

void SummaryBuilder::add_attachment(const AttachmentIndex& index) {
  attachments_.push_back(index);
  statistics_.attachment_count = static_cast<std::uint32_t>(attachments_.size());
}

void SummaryBuilder::add_metadata(const MetadataIndex& index) {
  metadata_.push_back(index);
  statistics_.metadata_count = static_cast<std::uint32_t>(metadata_.size());
}

ByteVector SummaryBuilder::encode_tail(std::uint64_t data_end_offset, std::uint32_t data_section_crc) const {
  ByteVector out;
  append_data_end(out, data_section_crc);
  const std::uint64_t summary_start = data_end_offset + out.size();
  const std::size_t summary_begin = out.size();

  std::vector<SummaryOffset> groups;
  const auto group = [&](Opcode op, auto&& append_all) {
    const std::size_t begin = out.size();
    append_all();
    if (out.size() > begin) {
      groups.push_back({static_cast<std::uint8_t>(op), data_end_offset + begin, out.size() - begin});
    }
  };

  group(Opcode::Schema, [&] {
    for (const auto& [id, schema] : schemas_) append_schema(out, schema);
  });
  group(Opcode::Channel, [&] {
    for (const auto& [id, channel] : channels_) append_channel(out, channel);
  });
  group(Opcode::Statistics, [&] { append_statistics(out, statistics_); });
  group(Opcode::ChunkIndex, [&] {
    for (const auto& c : chunks_) append_chunk_index(out, c);
  });
  group(Opcode::AttachmentIndex, [&] {
    for (const auto& a : attachments_) append_attachment_index(out, a);
  });
  group(Opcode::MetadataIndex, [&] {
    for (const auto& m : metadata_) append_metadata_index(out, m);
  });

  const std::uint64_t summary_offset_start = data_end_offset + out.size();
  for (const auto& g : groups) append_summary_offset(out, g);

  Footer footer;
  footer.summary_start = summary_start;
  footer.summary_offset_start = summary_offset_start;
  const std::size_t footer_begin = out.size();
  append_footer(out, footer);
  // The summary CRC covers the summary and summary offset sections and the footer up to summary_crc.
  util::Crc32 crc;
  crc.update(ByteSpan(out).subspan(summary_begin, footer_begin + kRecordPrefixBytes + 16 - summary_begin));
  footer.summary_crc = crc.value();
  out.resize(footer_begin);
  append_footer(out, footer);
  out.insert(out.end(), kMagic.begin(), kMagic.end());
  return out;
}

}  // namespace thermolio::mcap
