#include "common/livox/CommandFrame.hpp"

#include <cstdio>
#include <string>

#include "common/livox/Crc.hpp"

namespace thermolio::livox {
namespace {

std::string hex(std::uint32_t v, int digits) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%0*x", digits, static_cast<unsigned>(v));
  return text;
}

[[noreturn]] void fail_frame(ProtocolErrorKind kind, std::size_t size, const std::string& what) {
  throw ProtocolError(kind, "command frame of " + std::to_string(size) + " bytes: " + what);
}

}  // namespace

Bytes encode_frame(const Frame& frame) {
  const std::size_t length = kMinFrameBytes + frame.data.size();
  if (length > kMaxFrameBytes) {
    throw ProtocolError(ProtocolErrorKind::kBadPayload,
                        "command " + std::to_string(frame.cmd_set) + "/" + std::to_string(frame.cmd_id) +
                            ": body of " + std::to_string(frame.data.size()) + " bytes does not fit a frame");
  }
  Bytes out;
  out.reserve(length);
  append_u8(out, kStartOfFrame);
  append_u8(out, kProtocolVersion);
  append_u16_le(out, static_cast<std::uint16_t>(length));
  append_u8(out, static_cast<std::uint8_t>(frame.packet_type));
  append_u16_le(out, frame.seq);
  append_u16_le(out, preamble_crc16(ByteSpan(out.data(), kPreambleBytes)));
  append_u8(out, frame.cmd_set);
  append_u8(out, frame.cmd_id);
  out.insert(out.end(), frame.data.begin(), frame.data.end());
  append_u32_le(out, frame_crc32(out));
  return out;
}

Frame decode_frame(ByteSpan bytes) {
  const std::size_t size = bytes.size();
  if (size == 0) fail_frame(ProtocolErrorKind::kTruncated, size, "truncated: empty");
  if (load_u8(bytes.data()) != kStartOfFrame) {
    fail_frame(ProtocolErrorKind::kBadStartOfFrame, size,
               "bad sof " + hex(load_u8(bytes.data()), 2) + " (expected 0xaa)");
  }
  if (size < kHeaderBytes) {
    fail_frame(ProtocolErrorKind::kTruncated, size,
               "truncated: header needs " + std::to_string(kHeaderBytes) + " bytes");
  }
  const std::uint16_t stored_crc16 = load_u16_le(bytes.data() + kPreambleBytes);
  const std::uint16_t computed_crc16 = preamble_crc16(bytes.first(kPreambleBytes));
  if (stored_crc16 != computed_crc16) {
    fail_frame(ProtocolErrorKind::kPreambleCrcMismatch, size,
               "preamble CRC mismatch (stored " + hex(stored_crc16, 4) + ", computed " +
                   hex(computed_crc16, 4) + ")");
  }
  const std::uint8_t version = load_u8(bytes.data() + 1);
  if (version != kProtocolVersion)
    fail_frame(ProtocolErrorKind::kBadVersion, size, "unsupported version " + std::to_string(version));
  const std::size_t length = load_u16_le(bytes.data() + 2);
  if (length < kMinFrameBytes) {
    fail_frame(
        ProtocolErrorKind::kLengthMismatch, size,
        "length field " + std::to_string(length) + " is below the minimum " + std::to_string(kMinFrameBytes));
  }
  if (size < length) {
    fail_frame(ProtocolErrorKind::kTruncated, size,
               "truncated: length field says " + std::to_string(length) + " bytes");
  }
  if (size > length) {
    fail_frame(ProtocolErrorKind::kLengthMismatch, size,
               "length mismatch: length field says " + std::to_string(length) + " bytes");
  }
  const std::uint8_t packet_type = load_u8(bytes.data() + 4);
  if (packet_type > static_cast<std::uint8_t>(PacketType::kMessage)) {
    fail_frame(ProtocolErrorKind::kBadPacketType, size, "unknown packet type " + std::to_string(packet_type));
  }
  const std::uint32_t stored_crc32 = load_u32_le(bytes.data() + length - 4);
  const std::uint32_t computed_crc32 = frame_crc32(bytes.first(length - 4));
  if (stored_crc32 != computed_crc32) {
    fail_frame(
        ProtocolErrorKind::kFrameCrcMismatch, size,
        "frame CRC mismatch (stored " + hex(stored_crc32, 8) + ", computed " + hex(computed_crc32, 8) + ")");
  }
  Frame frame;
  frame.packet_type = static_cast<PacketType>(packet_type);
  frame.seq = load_u16_le(bytes.data() + 5);
  frame.cmd_set = load_u8(bytes.data() + kHeaderBytes);
  frame.cmd_id = load_u8(bytes.data() + kHeaderBytes + 1);
  frame.data.assign(bytes.begin() + kHeaderBytes + 2,
                    bytes.begin() + static_cast<std::ptrdiff_t>(length - 4));
  return frame;
}

FrameResult try_decode_frame(ByteSpan bytes) noexcept {
  FrameResult result;
  try {
    result.frame = decode_frame(bytes);
  } catch (const ProtocolError& e) {
    result.error = e;
  } catch (const std::exception& e) {  // std::bad_alloc from the body copy: report, never escape noexcept
    result.error = ProtocolError(ProtocolErrorKind::kBadPayload, e.what());
  }
  return result;
}

}  // namespace thermolio::livox
