// encode_cdr / decode_cdr against Cyclone itself: the bytes must be the ones a DataWriter puts on the wire
// (taken back with a SerializedReader), and decoding must refuse malformed input without reading past it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "LoopbackDomain.hpp"
#include "common/dds/Cdr.hpp"
#include "common/dds/SerializedReader.hpp"
#include "common/dds/Writer.hpp"

namespace thermolio::dds {
namespace {

using testing::eventually;
using ::testing::HasSubstr;

struct RawFrame {
  std::string device = "rig-cdr";
  std::string format = "Mono16";
  std::vector<uint16_t> pixels;
  thermolio_msg_RawThermalFrame msg{};
  RawFrame() {
    pixels.resize(64 * 48);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint16_t(i * 37 + 11);
    msg.device_id = borrow(device);
    msg.stamp_ns = 1'765'000'000'000'000'123;
    msg.device_stamp_ns = -42;
    msg.frame_number = 987654321;
    msg.width = 64;
    msg.height = 48;
    msg.pixel_format = borrow(format);
    msg.pixels = borrow_sequence<dds_sequence_uint16>(std::span(pixels));
  }
};

TEST(Cdr, EncodedBytesEqualWhatAWriterSends) {
  Participant writer_side{ParticipantConfig{}};
  Participant reader_side{ParticipantConfig{}};
  SerializedReader reader(reader_side, topic_spec(TopicId::RawThermal));
  Writer<thermolio_msg_RawThermalFrame> writer(writer_side);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  RawFrame frame;
  writer.write(frame.msg);
  std::vector<uint8_t> wire;
  ASSERT_TRUE(eventually([&] {
    reader.take([&](const SerializedSample& s) { wire.assign(s.cdr.begin(), s.cdr.end()); });
    return !wire.empty();
  }));
  EXPECT_EQ(encode_cdr(frame.msg), wire);
}

TEST(Cdr, OddSizedSamplesArePaddedAsCycloneDoes) {
  // A Livox type-2 packet is 1362 bytes: the body is not a multiple of 4, so the wire form carries padding
  // and says so in the encapsulation options.
  Participant writer_side{ParticipantConfig{}};
  Participant reader_side{ParticipantConfig{}};
  SerializedReader reader(reader_side, topic_spec(TopicId::RawLidar));
  Writer<thermolio_msg_RawLidarPacket> writer(writer_side);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const std::string device = "rig-odd", model = "avia";
  std::vector<uint8_t> packet(1362);
  for (size_t i = 0; i < packet.size(); ++i) packet[i] = uint8_t(i * 7);
  thermolio_msg_RawLidarPacket m{};
  m.device_id = borrow(device);
  m.stamp_ns = 42;
  m.sensor_model = borrow(model);
  m.packet = borrow_sequence<dds_sequence_octet>(std::span(packet));
  writer.write(m);
  std::vector<uint8_t> wire;
  ASSERT_TRUE(eventually([&] {
    reader.take([&](const SerializedSample& s) { wire.assign(s.cdr.begin(), s.cdr.end()); });
    return !wire.empty();
  }));
  const auto ours = encode_cdr(m);
  EXPECT_EQ(ours, wire);
  EXPECT_EQ(ours.size() % 4, 0u);
  auto back = decode_cdr<thermolio_msg_RawLidarPacket>(wire, "wire");
  const auto bytes = elements(back->packet);
  EXPECT_EQ(std::vector<uint8_t>(bytes.begin(), bytes.end()), packet);
}

TEST(Cdr, DecodeRoundTripsEveryField) {
  RawFrame frame;
  const auto cdr = encode_cdr(frame.msg);
  auto back = decode_cdr<thermolio_msg_RawThermalFrame>(cdr, "test");
  EXPECT_EQ(view(back->device_id), frame.device);
  EXPECT_EQ(back->stamp_ns, frame.msg.stamp_ns);
  EXPECT_EQ(back->device_stamp_ns, -42);
  EXPECT_EQ(back->frame_number, 987654321u);
  EXPECT_EQ(back->width, 64u);
  EXPECT_EQ(view(back->pixel_format), "Mono16");
  const auto px = elements(back->pixels);
  EXPECT_EQ(std::vector<uint16_t>(px.begin(), px.end()), frame.pixels);
}

TEST(Cdr, RefusesShortUnknownAndTruncatedInput) {
  RawFrame frame;
  const auto cdr = encode_cdr(frame.msg);
  EXPECT_THAT([] { decode_cdr<thermolio_msg_RawImu>(std::vector<uint8_t>{0, 1}, "short.mcap #1"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("short.mcap #1")));
  std::vector<uint8_t> xcdr2 = cdr;
  xcdr2[1] = 0x07;
  EXPECT_THAT([&] { decode_cdr<thermolio_msg_RawThermalFrame>(xcdr2, "x"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("not plain CDR")));
  // Every truncation of a real sample is refused (the pixel sequence's length then points past the end).
  for (size_t n = 4; n < cdr.size(); n += 97) {
    const std::vector<uint8_t> cut(cdr.begin(), cdr.begin() + long(n));
    EXPECT_THROW(decode_cdr<thermolio_msg_RawThermalFrame>(cut, "cut"), std::invalid_argument) << n;
  }
}

TEST(Cdr, RandomBytesNeverCrash) {
  std::mt19937 rng(7);
  size_t accepted = 0;
  for (int i = 0; i < 2000; ++i) {
    std::vector<uint8_t> bytes(4 + rng() % 200);
    for (auto& b : bytes) b = uint8_t(rng());
    bytes[0] = 0;
    bytes[1] = 1;
    try {
      auto imu = decode_cdr<thermolio_msg_RawImu>(bytes, "random");
      ++accepted;
    } catch (const std::invalid_argument&) {
    }
  }
  // Most random strings fail the device_id length check; the point is that none crashed (ASan run).
  EXPECT_LT(accepted, 2000u);
}

}  // namespace
}  // namespace thermolio::dds
