#pragma once
// Bounds-checked reads of MCAP's primitive types from a record body. Every length read from the input is
// checked against the bytes that are actually left before anything is allocated, so hostile input can ask
// for at most what it contains.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/mcap/Records.hpp"
#include "common/util/LittleEndian.hpp"

namespace thermolio::mcap {

// Malformed bytes inside a record. The reader catches it and adds the file name and offset.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A little-endian u64 at the start of `b`, which the caller has checked holds at least 8 bytes (record
// lengths in the framing, before a ByteReader is set up).
inline std::uint64_t load_u64_le(ByteSpan b) { return util::load_u64_le(b.data()); }

class ByteReader {
 public:
  ByteReader(ByteSpan bytes, std::string_view what) : bytes_(bytes), what_(what) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(take(1)[0]); }
  std::uint16_t u16() { return util::load_u16_le(take(2).data()); }
  std::uint32_t u32() { return util::load_u32_le(take(4).data()); }
  std::uint64_t u64() { return util::load_u64_le(take(8).data()); }

  ByteSpan bytes(std::uint64_t n) { return take(n); }
  ByteSpan u32_prefixed_bytes() { return take(u32()); }
  ByteSpan u64_prefixed_bytes() { return take(u64()); }
  std::string string() {
    const ByteSpan s = take(u32());
    return std::string(reinterpret_cast<const char*>(s.data()), s.size());
  }
  ByteSpan rest() { return take(remaining()); }

  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::size_t position() const { return pos_; }

 private:
  ByteSpan take(std::uint64_t n) {
    if (n > remaining()) {
      throw FormatError(std::string(what_) + ": field of " + std::to_string(n) + " bytes at byte " +
                        std::to_string(pos_) + " overruns the " + std::to_string(bytes_.size()) +
                        "-byte record");
    }
    const ByteSpan s = bytes_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }

  ByteSpan bytes_;
  std::size_t pos_ = 0;
  std::string_view what_;
};

}  // namespace thermolio::mcap
