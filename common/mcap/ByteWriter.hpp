#pragma once
// Appends MCAP's primitive types (little-endian integers, u32-length-prefixed strings and maps) to a buffer.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/mcap/Opcode.hpp"
#include "common/mcap/Records.hpp"
#include "common/util/LittleEndian.hpp"

namespace thermolio::mcap {

class ByteWriter {
 public:
  explicit ByteWriter(ByteVector& out) : out_(out) {}

  void u8(std::uint8_t v) { out_.push_back(std::byte{v}); }
  void u16(std::uint16_t v) { util::append_u16_le(out_, v); }
  void u32(std::uint32_t v) { util::append_u32_le(out_, v); }
  void u64(std::uint64_t v) { util::append_u64_le(out_, v); }

  void bytes(ByteSpan b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void string(std::string_view s) {
    u32(checked_u32(s.size(), "string"));
    bytes(std::as_bytes(std::span(s.data(), s.size())));
  }
  void u32_prefixed_bytes(ByteSpan b) {
    u32(checked_u32(b.size(), "byte array"));
    bytes(b);
  }

  // Map/Array length prefixes count bytes, which are known only after the entries are written: reserve the
  // prefix, write the entries, then patch it.
  std::size_t begin_u32_length() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void end_u32_length(std::size_t at) {
    const std::uint32_t n = checked_u32(out_.size() - at - 4, "map or array");
    util::store_u32_le(out_.data() + at, n);
  }

  // Record framing: opcode + u64 content length, patched by end_record().
  std::size_t begin_record(Opcode op) {
    u8(static_cast<std::uint8_t>(op));
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(std::size_t at) {
    const std::uint64_t n = out_.size() - at - 8;
    util::store_u64_le(out_.data() + at, n);
  }

  ByteVector& buffer() { return out_; }

 private:
  static std::uint32_t checked_u32(std::size_t n, const char* what) {
    if (n > 0xFFFFFFFFu) {
      throw std::length_error(std::string("MCAP ") + what + " of " + std::to_string(n) +
                              " bytes exceeds the u32 length prefix");
    }
    return static_cast<std::uint32_t>(n);
  }

  ByteVector& out_;
};

}  // namespace thermolio::mcap
