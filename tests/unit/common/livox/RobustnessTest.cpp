// Hostile input: every prefix, every single-bit flip, random bytes. Nothing may crash; damaged frames must
// be refused, never decoded as something else.
#include <gtest/gtest.h>

#include <random>

#include "common/livox/Commands.hpp"
#include "common/livox/DataPacket.hpp"

namespace thermolio::livox {
namespace {

std::vector<Bytes> sample_frames() {
  return {encode_message(HeartbeatRequest{}, 1),
          encode_message(HandshakeRequest{{10, 0, 0, 2}, 55501, 56501, 57501}, 2),
          encode_message(HeartbeatAck{0, 1, 0, 0x200}, 3),
          encode_message(BroadcastMessage{"3GGDJ6K00100011", 6, 0}, 4),
          encode_message(AbnormalStatusPush{0x80000001u}, 5)};
}

std::vector<Bytes> sample_packets() {
  std::vector<Bytes> packets;
  for (std::uint8_t t = 0; t < 7; ++t) {
    DataPacketHeader h;
    h.data_type = t;
    const DataTypeLayout layout = *layout_of(t);
    if (t == 6) {
      packets.push_back(encode_data_packet(h, ImuSample{1, 2, 3, 4, 5, 6}));
    } else if (t % 2 == 0) {
      packets.push_back(encode_data_packet(h, std::vector<CartesianSample>(layout.firings * layout.returns)));
    } else {
      packets.push_back(encode_data_packet(h, std::vector<SphericalSample>(layout.firings * layout.returns)));
    }
  }
  return packets;
}

TEST(LivoxRobustness, EveryProperPrefixOfAFrameIsRefused) {
  for (const Bytes& frame : sample_frames()) {
    for (std::size_t n = 0; n < frame.size(); ++n) {
      const FrameResult r = try_decode_frame(ByteSpan(frame).first(n));
      EXPECT_FALSE(r.ok()) << "prefix " << n << " of " << frame.size();
    }
    EXPECT_TRUE(try_decode_frame(frame).ok());
  }
}

TEST(LivoxRobustness, EveryProperPrefixOfAPacketIsRefused) {
  for (const Bytes& packet : sample_packets()) {
    for (std::size_t n = 0; n < packet.size(); ++n) {
      EXPECT_THROW(parse_data_packet(ByteSpan(packet).first(n), kAviaPointIntervalNs), ProtocolError)
          << "prefix " << n << " of " << packet.size();
    }
  }
}

TEST(LivoxRobustness, EverySingleBitFlipIsCaughtByACrc) {
  for (const Bytes& frame : sample_frames()) {
    for (std::size_t bit = 0; bit < frame.size() * 8; ++bit) {
      Bytes damaged = frame;
      damaged[bit / 8] ^= static_cast<std::byte>(1u << (bit % 8));
      EXPECT_FALSE(try_decode_frame(damaged).ok()) << "bit " << bit << " of " << frame.size() << " bytes";
    }
  }
}

TEST(LivoxRobustness, RandomBytesNeverCrash) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(0, 1400);
  DataPacket packet;
  std::size_t accepted_frames = 0;
  for (int i = 0; i < 20000; ++i) {
    Bytes bytes(length(rng));
    for (auto& b : bytes) b = static_cast<std::byte>(byte(rng));
    if (i % 2 == 0 && !bytes.empty()) bytes[0] = std::byte{kStartOfFrame};
    accepted_frames += try_decode_frame(bytes).ok() ? 1 : 0;
    try {
      parse_data_packet(bytes, kMid70PointIntervalNs, packet);
    } catch (const ProtocolError&) {
    }
  }
  EXPECT_EQ(accepted_frames, 0u);  // 2^-48 odds per datagram of passing both CRCs
}

TEST(LivoxRobustness, RandomBytesOfTheRightSizeParseOrThrowProtocolError) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> byte(0, 255);
  DataPacket packet;
  for (int i = 0; i < 5000; ++i) {
    const std::uint8_t type = static_cast<std::uint8_t>(i % 7);
    Bytes bytes(layout_of(type)->packet_bytes());
    for (auto& b : bytes) b = static_cast<std::byte>(byte(rng));
    bytes[9] = static_cast<std::byte>(type);
    try {
      parse_data_packet(bytes, kAviaPointIntervalNs, packet);
    } catch (const ProtocolError& e) {
      EXPECT_EQ(e.kind(), ProtocolErrorKind::kBadTimestamp) << e.what();
    }
  }
}

}  // namespace
}  // namespace thermolio::livox
