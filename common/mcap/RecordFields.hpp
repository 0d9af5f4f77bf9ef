#pragma once
// The fields of MCAP's records, each record's list written once and used both ways: with a FieldWriter
// (RecordEncoder) it appends the record's members, with a FieldReader (RecordDecoder) it fills them from a
// record body, bounds-checked (ByteReader). So the writer and the reader cannot disagree on a field's order
// or width. A field's wire type is its member's type in Records.hpp (std::uint16_t: u16, std::string: a
// u32-prefixed string, ByteVector: u32-prefixed bytes, the maps and arrays by name for their errors).
//
// A record's fields: fields(io, record) calls io(member, ...) on the members in file order; `record` is const
// for the writer. Records with parts of their own (Message data, Chunk records, Attachment CRC) list their
// fixed part here and add the rest in the encoder and decoder.
#include <concepts>
#include <cstdint>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/mcap/ByteReader.hpp"
#include "common/mcap/ByteWriter.hpp"
#include "common/mcap/Records.hpp"

namespace thermolio::mcap {

using U64Pairs = std::vector<std::pair<std::uint64_t, std::uint64_t>>;
using U16U64Map = std::map<std::uint16_t, std::uint64_t>;

// A map or array field with the name its errors give ("Channel metadata").
template <typename M>
struct NamedField {
  M& value;
  const char* what;
};
template <typename M>
NamedField<M> named(M& value, const char* what) {
  return {value, what};
}

template <typename T>
inline constexpr bool kIsWireScalar = std::same_as<T, std::uint8_t> || std::same_as<T, std::uint16_t> ||
                                      std::same_as<T, std::uint32_t> || std::same_as<T, std::uint64_t>;

class FieldWriter {
 public:
  explicit FieldWriter(ByteWriter& w) : w_(w) {}

  template <typename... Fields>
  void operator()(const Fields&... values) {
    (field(values), ...);
  }

 private:
  template <typename T>
  requires kIsWireScalar<T>
  void field(T v) {
    if constexpr (sizeof(T) == 1) w_.u8(v);
    if constexpr (sizeof(T) == 2) w_.u16(v);
    if constexpr (sizeof(T) == 4) w_.u32(v);
    if constexpr (sizeof(T) == 8) w_.u64(v);
  }
  void field(const std::string& s) { w_.string(s); }
  void field(const ByteVector& b) { w_.u32_prefixed_bytes(b); }
  void field(const NamedField<const StringMap>& map) {
    const auto at = w_.begin_u32_length();
    for (const auto& [key, value] : map.value) {
      w_.string(key);
      w_.string(value);
    }
    w_.end_u32_length(at);
  }
  void field(const NamedField<const U16U64Map>& map) {
    w_.u32(static_cast<std::uint32_t>(map.value.size() * 10));
    for (const auto& [key, value] : map.value) {
      w_.u16(key);
      w_.u64(value);
    }
  }
  void field(const NamedField<const U64Pairs>& pairs) {
    w_.u32(static_cast<std::uint32_t>(pairs.value.size() * 16));
    for (const auto& [first, second] : pairs.value) {
      w_.u64(first);
      w_.u64(second);
    }
  }

  ByteWriter& w_;
};

// Errors (FormatError) name the record, or the record and its field for the maps and arrays.
class FieldReader {
 public:
  explicit FieldReader(ByteReader& r) : r_(r) {}

  template <typename... Fields>
  void operator()(Fields&&... values) {
    (field(values), ...);
  }

 private:
  template <typename T>
  requires kIsWireScalar<T>
  void field(T& v) {
    if constexpr (sizeof(T) == 1) v = r_.u8();
    if constexpr (sizeof(T) == 2) v = r_.u16();
    if constexpr (sizeof(T) == 4) v = r_.u32();
    if constexpr (sizeof(T) == 8) v = r_.u64();
  }
  void field(std::string& s) { s = r_.string(); }
  void field(ByteVector& b) {
    const ByteSpan data = r_.u32_prefixed_bytes();
    b.assign(data.begin(), data.end());
  }
  void field(const NamedField<StringMap>& map) {
    ByteReader entries(r_.u32_prefixed_bytes(), map.what);
    map.value.clear();
    while (entries.remaining() > 0) {
      std::string key = entries.string();
      map.value[std::move(key)] = entries.string();
    }
  }
  void field(const NamedField<U16U64Map>& map) {
    const ByteSpan bytes = r_.u32_prefixed_bytes();
    if (bytes.size() % 10 != 0) {
      throw FormatError(std::string(map.what) + ": map of " + std::to_string(bytes.size()) +
                        " bytes is not a whole number of (u16, u64) entries");
    }
    ByteReader entries(bytes, map.what);
    map.value.clear();
    while (entries.remaining() > 0) {
      const std::uint16_t key = entries.u16();
      map.value[key] = entries.u64();
    }
  }
  // `what` names the record: "Message Index".
  void field(const NamedField<U64Pairs>& pairs) {
    const ByteSpan bytes = r_.u32_prefixed_bytes();
    if (bytes.size() % 16 != 0) {
      throw FormatError(std::string(pairs.what) + ": array of " + std::to_string(bytes.size()) +
                        " bytes is not a whole number of (timestamp, offset) entries");
    }
    const std::string entries_name = std::string(pairs.what) + " entries";
    ByteReader entries(bytes, entries_name);
    pairs.value.clear();
    pairs.value.reserve(bytes.size() / 16);
    while (entries.remaining() > 0) {
      const std::uint64_t first = entries.u64();
      pairs.value.emplace_back(first, entries.u64());
    }
  }

  ByteReader& r_;
};

// R is the record type, const or not.
template <typename R, typename Record>
concept RecordOf = std::same_as<std::remove_const_t<R>, Record>;

template <typename IO, RecordOf<Header> R>
void fields(IO& io, R& h) {
  io(h.profile, h.library);
}
template <typename IO, RecordOf<Footer> R>
void fields(IO& io, R& f) {
  io(f.summary_start, f.summary_offset_start, f.summary_crc);
}
template <typename IO, RecordOf<Schema> R>
void fields(IO& io, R& s) {
  io(s.id, s.name, s.encoding, s.data);
}
template <typename IO, RecordOf<Channel> R>
void fields(IO& io, R& c) {
  io(c.id, c.schema_id, c.topic, c.message_encoding, named(c.metadata, "Channel metadata"));
}
// The fixed part; the data (to the record's end) follows.
template <typename IO, RecordOf<MessageView> R>
void fields(IO& io, R& m) {
  io(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns);
}
// The fixed part; the u64-prefixed records (compressed_size bytes) follow.
template <typename IO, RecordOf<ChunkHeader> R>
void fields(IO& io, R& c) {
  io(c.message_start_time_ns, c.message_end_time_ns, c.uncompressed_size, c.uncompressed_crc, c.compression);
}
template <typename IO, RecordOf<MessageIndex> R>
void fields(IO& io, R& index) {
  io(index.channel_id, named(index.entries, "Message Index"));
}
template <typename IO, RecordOf<ChunkIndex> R>
void fields(IO& io, R& c) {
  io(c.message_start_time_ns, c.message_end_time_ns, c.chunk_start_offset, c.chunk_length,
     named(c.message_index_offsets, "Chunk Index message_index_offsets"), c.message_index_length,
     c.compression, c.compressed_size, c.uncompressed_size);
}
template <typename IO, RecordOf<AttachmentIndex> R>
void fields(IO& io, R& a) {
  io(a.offset, a.length, a.log_time_ns, a.create_time_ns, a.data_size, a.name, a.media_type);
}
template <typename IO, RecordOf<MetadataIndex> R>
void fields(IO& io, R& m) {
  io(m.offset, m.length, m.name);
}
template <typename IO, RecordOf<Statistics> R>
void fields(IO& io, R& s) {
  io(s.message_count, s.schema_count, s.channel_count, s.attachment_count, s.metadata_count, s.chunk_count,
     s.message_start_time_ns, s.message_end_time_ns,
     named(s.channel_message_counts, "Statistics channel_message_counts"));
}
template <typename IO, RecordOf<SummaryOffset> R>
void fields(IO& io, R& s) {
  io(s.group_opcode, s.group_start, s.group_length);
}

// One whole record: opcode, length, the fields.
template <typename Record>
void append_record(ByteVector& out, Opcode op, const Record& record) {
  ByteWriter w(out);
  const auto at = w.begin_record(op);
  FieldWriter io(w);
  fields(io, record);
  w.end_record(at);
}

// A record from its body; `what` names it in errors ("Chunk Index").
template <typename Record>
Record parse_record(ByteSpan body, const char* what) {
  ByteReader r(body, what);
  FieldReader io(r);
  Record record;
  fields(io, record);
  return record;
}

}  // namespace thermolio::mcap
