#include "common/mavlink/MavlinkFrame.hpp"

#include <stdexcept>

#include "common/mavlink/MavlinkMessages.hpp"
#include "common/util/LittleEndian.hpp"

namespace thermolio::mavlink {
namespace {

std::uint8_t at(ByteSpan b, std::size_t i) { return static_cast<std::uint8_t>(b[i]); }

constexpr std::size_t kHeaderV1 = 6;  // magic, len, seq, sys, comp, msgid
constexpr std::size_t kHeaderV2 = 10;  // magic, len, incompat, compat, seq, sys, comp, msgid x3
constexpr std::size_t kChecksumBytes = 2;

std::uint16_t frame_crc(ByteSpan after_magic, std::uint8_t extra) {
  return crc_x25_byte(extra, crc_x25(after_magic));
}

}  // namespace

std::uint16_t crc_x25_byte(std::uint8_t byte, std::uint16_t crc) noexcept {
  std::uint8_t tmp = byte ^ static_cast<std::uint8_t>(crc & 0xFF);
  tmp ^= static_cast<std::uint8_t>(tmp << 4);
  return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

std::uint16_t crc_x25(ByteSpan bytes, std::uint16_t crc) noexcept {
  for (std::byte b : bytes) crc = crc_x25_byte(static_cast<std::uint8_t>(b), crc);
  return crc;
}

std::optional<std::uint8_t> crc_extra(std::uint32_t message_id) noexcept {
  switch (message_id) {
    case Heartbeat::kId: return Heartbeat::kCrcExtra;
    case SystemTime::kId: return SystemTime::kCrcExtra;
    case ScaledImu::kId: return ScaledImu::kCrcExtra;
    case RawImu::kId: return RawImu::kCrcExtra;
    case HighresImu::kId: return HighresImu::kCrcExtra;
    case Timesync::kId: return Timesync::kCrcExtra;
    default: return std::nullopt;
  }
}

DatagramFrames parse_datagram(ByteSpan d) {
  DatagramFrames out;
  auto problem = [&](const std::string& text) {
    if (out.first_problem.empty()) out.first_problem = text;
  };
  std::size_t i = 0;
  while (i < d.size()) {
    const std::uint8_t magic = at(d, i);
    if (magic != kMagicV1 && magic != kMagicV2) {
      // Garbage up to the next magic byte: one count for the stretch.
      ++out.malformed;
      problem("byte " + std::to_string(i) + " is not a MAVLink magic byte (0xFE, 0xFD)");
      while (i < d.size() && at(d, i) != kMagicV1 && at(d, i) != kMagicV2) ++i;
      continue;
    }
    const bool v2 = magic == kMagicV2;
    const std::size_t header = v2 ? kHeaderV2 : kHeaderV1;
    if (d.size() - i < header) {
      ++out.malformed;
      problem("a frame cut short in its header at byte " + std::to_string(i));
      break;
    }
    const std::size_t length = at(d, i + 1);
    const std::uint8_t incompat = v2 ? at(d, i + 2) : 0;
    const bool is_signed = v2 && (incompat & kIncompatSigned) != 0;
    const std::size_t total = header + length + kChecksumBytes + (is_signed ? kSignatureBytes : 0);
    if (d.size() - i < total) {
      ++out.malformed;
      problem("a frame of " + std::to_string(total) + " bytes cut short at " + std::to_string(d.size() - i));
      break;
    }
    Frame f;
    f.version = v2 ? 2 : 1;
    f.signed_frame = is_signed;
    if (v2) {
      f.sequence = at(d, i + 4);
      f.system_id = at(d, i + 5);
      f.component_id = at(d, i + 6);
      f.message_id = at(d, i + 7) | (at(d, i + 8) << 8) | (static_cast<std::uint32_t>(at(d, i + 9)) << 16);
    } else {
      f.sequence = at(d, i + 2);
      f.system_id = at(d, i + 3);
      f.component_id = at(d, i + 4);
      f.message_id = at(d, i + 5);
    }
    const auto extra = crc_extra(f.message_id);
    if (v2 && (incompat & ~kIncompatSigned) != 0) {
      ++out.malformed;  // an incompatibility flag we do not know: the frame must not be read
      problem("message " + std::to_string(f.message_id) + " has unknown incompatibility flags " +
              std::to_string(incompat));
    } else if (!extra) {
      ++out.unknown_message;
    } else {
      const std::uint16_t expected = frame_crc(d.subspan(i + 1, header - 1 + length), *extra);
      const std::uint16_t got = util::load_u16_le(d.data() + i + header + length);
      if (expected != got) {
        ++out.bad_checksum;
        problem("message " + std::to_string(f.message_id) + " has a wrong checksum");
      } else {
        f.payload.assign(d.begin() + static_cast<std::ptrdiff_t>(i + header),
                         d.begin() + static_cast<std::ptrdiff_t>(i + header + length));
        out.frames.push_back(std::move(f));
      }
    }
    i += total;
  }
  return out;
}

Bytes encode_v2(std::uint32_t message_id, ByteSpan payload, std::uint8_t sequence, std::uint8_t system_id,
                std::uint8_t component_id) {
  const auto extra = crc_extra(message_id);
  if (!extra) throw std::invalid_argument("MAVLink message " + std::to_string(message_id) + " is not one we know");
  if (message_id > 0xFFFFFF) throw std::invalid_argument("MAVLink message id beyond 24 bits");
  std::size_t length = payload.size();
  while (length > 1 && payload[length - 1] == std::byte{0}) --length;  // MAVLink 2 cuts trailing zeros
  if (length > 255) throw std::invalid_argument("MAVLink payload longer than 255 bytes");
  Bytes out;
  out.reserve(kHeaderV2 + length + kChecksumBytes);
  util::append_u8(out, kMagicV2);
  util::append_u8(out, static_cast<std::uint8_t>(length));
  util::append_u8(out, 0);  // incompatibility flags: unsigned
  util::append_u8(out, 0);  // compatibility flags
  util::append_u8(out, sequence);
  util::append_u8(out, system_id);
  util::append_u8(out, component_id);
  util::append_u8(out, static_cast<std::uint8_t>(message_id & 0xFF));
  util::append_u8(out, static_cast<std::uint8_t>((message_id >> 8) & 0xFF));
  util::append_u8(out, static_cast<std::uint8_t>((message_id >> 16) & 0xFF));
  out.insert(out.end(), payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(length));
  util::append_u16_le(out, frame_crc(ByteSpan(out).subspan(1), *extra));
  return out;
}

Bytes encode_v1(std::uint32_t message_id, ByteSpan payload, std::uint8_t sequence, std::uint8_t system_id,
                std::uint8_t component_id) {
  const auto extra = crc_extra(message_id);
  if (!extra || message_id > 255) {
    throw std::invalid_argument("MAVLink message " + std::to_string(message_id) + " cannot go in a v1 frame");
  }
  if (payload.size() > 255) throw std::invalid_argument("MAVLink payload longer than 255 bytes");
  Bytes out;
  util::append_u8(out, kMagicV1);
  util::append_u8(out, static_cast<std::uint8_t>(payload.size()));
  util::append_u8(out, sequence);
  util::append_u8(out, system_id);
  util::append_u8(out, component_id);
  util::append_u8(out, static_cast<std::uint8_t>(message_id));
  out.insert(out.end(), payload.begin(), payload.end());
  util::append_u16_le(out, frame_crc(ByteSpan(out).subspan(1), *extra));
  return out;
}

}  // namespace thermolio::mavlink
