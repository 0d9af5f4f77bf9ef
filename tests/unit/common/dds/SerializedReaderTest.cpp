// SerializedReader (samples as CDR bytes, for the recorder) and device_id_from_cdr, which must read the key
// of real samples and refuse anything malformed without reading past the buffer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "LoopbackDomain.hpp"
#include "common/dds/SerializedReader.hpp"
#include "common/dds/Writer.hpp"

namespace thermolio::dds {
namespace {

using testing::eventually;
using ::testing::HasSubstr;

// Takes until `count` samples arrived (copying their bytes) or the timeout passed.
std::vector<std::vector<uint8_t>> take_cdr(SerializedReader& reader, size_t count,
                                           std::vector<SampleMeta>* metas = nullptr) {
  std::vector<std::vector<uint8_t>> out;
  eventually([&] {
    reader.take([&](const SerializedSample& s) {
      out.emplace_back(s.cdr.begin(), s.cdr.end());
      if (metas) metas->push_back(s.meta);
    });
    return out.size() >= count;
  });
  return out;
}

uint32_t read_u32_le(const std::vector<uint8_t>& b, size_t at) {
  return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 | uint32_t(b[at + 3]) << 24;
}

class Serialized : public ::testing::Test {
 protected:
  Participant writer_side_{ParticipantConfig{}};
  Participant reader_side_{ParticipantConfig{}};
};

TEST_F(Serialized, PoseBytesAreXcdr1WithTheDeviceIdFirst) {
  SerializedReader reader(reader_side_, topic_spec(TopicId::Pose));
  Writer<thermolio_msg_Pose> writer(writer_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const std::string device = "rig-7", frame = "map";
  thermolio_msg_Pose pose{};
  pose.device_id = borrow(device);
  pose.frame_id = borrow(frame);
  pose.stamp_ns = 0x0102030405060708;
  writer.write(pose, 1234);

  std::vector<SampleMeta> metas;
  const auto samples = take_cdr(reader, 1, &metas);
  ASSERT_EQ(samples.size(), 1u);
  const std::vector<uint8_t>& cdr = samples[0];
  EXPECT_EQ(device_id_from_cdr(cdr), device);
  EXPECT_EQ(metas[0].source_time_ns, 1234);
  EXPECT_TRUE(metas[0].valid_data);

  // Encapsulation header: plain CDR (XCDR1) in the host's byte order, as the design requires for final
  // types: 0x0001 little-endian, 0x0000 big-endian.
  ASSERT_EQ(std::endian::native, std::endian::little) << "the offsets below assume a little-endian host";
  ASSERT_GE(cdr.size(), 4u);
  EXPECT_EQ(cdr[0], 0x00);
  EXPECT_EQ(cdr[1], 0x01) << "encapsulation 0x" << std::hex << int(cdr[0]) << int(cdr[1]);
  // Body (offsets relative to byte 4): u32 length 6, "rig-7\0", padding to 8, int64 stamp_ns. XCDR1 aligns
  // 8-byte members to 8 (XCDR2 would put it at 12).
  ASSERT_GE(cdr.size(), 4u + 16 + 8);
  EXPECT_EQ(read_u32_le(cdr, 4), 6u);
  EXPECT_EQ(std::memcmp(cdr.data() + 8, "rig-7", 6), 0);
  int64_t stamp = 0;
  std::memcpy(&stamp, cdr.data() + 4 + 16, sizeof(stamp));
  EXPECT_EQ(stamp, 0x0102030405060708);
}

TEST_F(Serialized, WorksForAnyCatalogueTopic) {
  SerializedReader reader(reader_side_, topic_spec(TopicId::Health));
  EXPECT_EQ(&reader.spec(), &topic_spec(TopicId::Health));
  Writer<thermolio_msg_Health> writer(writer_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const std::vector<std::string> devices = {"a", "rig-with-a-rather-long-name-0123456789", "r.3_x"};
  for (const auto& d : devices) {
    thermolio_msg_Health h{};
    h.device_id = borrow(d);
    writer.write(h);
  }
  const auto samples = take_cdr(reader, devices.size());
  ASSERT_EQ(samples.size(), devices.size());
  std::vector<std::string> got;
  for (const auto& s : samples) got.emplace_back(device_id_from_cdr(s));
  EXPECT_THAT(got, ::testing::UnorderedElementsAreArray(devices));
}

TEST_F(Serialized, HistoryDepthOverrideKeepsWhatTheCatalogueWouldOverwrite) {
  // Health keeps the last sample per rig; a recorder asks for all of them.
  SerializedReader latest(reader_side_, topic_spec(TopicId::Health));
  SerializedReader everything(reader_side_, topic_spec(TopicId::Health), 0);
  SerializedReader last_three(reader_side_, topic_spec(TopicId::Health), 3);
  Writer<thermolio_msg_Health> writer(writer_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 3; }));
  const std::string device = "deep";
  for (int64_t stamp = 1; stamp <= 5; ++stamp) {
    thermolio_msg_Health h{};
    h.device_id = borrow(device);
    h.stamp_ns = stamp;
    writer.write(h);
  }
  ASSERT_EQ(take_cdr(everything, 5).size(), 5u);
  EXPECT_EQ(take_cdr(last_three, 3).size(), 3u);
  EXPECT_EQ(take_cdr(latest, 1).size(), 1u);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(latest.take([](const SerializedSample&) {}), 0u);
  EXPECT_EQ(last_three.take([](const SerializedSample&) {}), 0u);
}

TEST_F(Serialized, DisposalsAreNotHandedOut) {
  SerializedReader reader(reader_side_, topic_spec(TopicId::Health));
  Writer<thermolio_msg_Health> writer(writer_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const std::string device = "disposed";
  thermolio_msg_Health h{};
  h.device_id = borrow(device);
  writer.write(h);
  writer.dispose(h);
  ASSERT_EQ(take_cdr(reader, 1).size(), 1u);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  size_t calls = 0;
  EXPECT_EQ(reader.take([&](const SerializedSample&) { ++calls; }), 0u);
  EXPECT_EQ(calls, 0u);
}

TEST_F(Serialized, AThrowingSinkPropagatesItsException) {
  SerializedReader reader(reader_side_, topic_spec(TopicId::Health));
  Writer<thermolio_msg_Health> writer(writer_side_);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  const std::string device = "sink";
  thermolio_msg_Health h{};
  h.device_id = borrow(device);
  writer.write(h);
  bool thrown = false;
  eventually([&] {
    try {
      reader.take([](const SerializedSample&) { throw std::runtime_error("disk full"); });
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "disk full");
      thrown = true;
    }
    return thrown;
  });
  EXPECT_TRUE(thrown);
}

// A real Pose sample's bytes, taken through SerializedReader.
std::vector<uint8_t> real_pose_cdr(const std::string& device) {
  Participant writer_side({});
  Participant reader_side({});
  SerializedReader reader(reader_side, topic_spec(TopicId::Pose));
  Writer<thermolio_msg_Pose> writer(writer_side);
  EXPECT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  thermolio_msg_Pose pose{};
  pose.device_id = borrow(device);
  const std::string frame = "map";
  pose.frame_id = borrow(frame);
  writer.write(pose);
  auto samples = take_cdr(reader, 1);
  return samples.empty() ? std::vector<uint8_t>{} : samples[0];
}

TEST(DeviceIdFromCdr, EveryPrefixOfARealSampleIsRefusedOrReadCorrectly) {
  const std::string device = "rig-prefix";
  const std::vector<uint8_t> cdr = real_pose_cdr(device);
  ASSERT_FALSE(cdr.empty());
  ASSERT_EQ(device_id_from_cdr(cdr), device);
  // Header (4) + length (4) + the string and its NUL: shorter prefixes cannot hold the key.
  const size_t needed = 8 + device.size() + 1;
  for (size_t n = 0; n < cdr.size(); ++n) {
    // A copy of exactly n bytes, so that a read past the end is a read past an allocation (ASan).
    const std::vector<uint8_t> prefix(cdr.begin(), cdr.begin() + static_cast<std::ptrdiff_t>(n));
    if (n < needed) {
      EXPECT_THROW(device_id_from_cdr(prefix), std::invalid_argument) << "prefix of " << n << " bytes";
    } else {
      EXPECT_EQ(device_id_from_cdr(prefix), device) << "prefix of " << n << " bytes";
    }
  }
}

TEST(DeviceIdFromCdr, ReadsBothByteOrdersAndBothEncodings) {
  const std::vector<uint8_t> cdr_be{0x00, 0x00, 0, 0, 0, 0, 0, 4, 'a', 'b', 'c', 0};
  const std::vector<uint8_t> cdr_le{0x00, 0x01, 0, 0, 4, 0, 0, 0, 'a', 'b', 'c', 0};
  const std::vector<uint8_t> cdr2_be{0x00, 0x06, 0, 0, 0, 0, 0, 4, 'a', 'b', 'c', 0};
  const std::vector<uint8_t> cdr2_le{0x00, 0x07, 0, 0, 4, 0, 0, 0, 'a', 'b', 'c', 0, 0xEE, 0xEE};
  for (const auto* bytes : {&cdr_be, &cdr_le, &cdr2_be, &cdr2_le})
    EXPECT_EQ(device_id_from_cdr(*bytes), "abc");
  // An empty device id is a one-byte string (just the NUL).
  EXPECT_EQ(device_id_from_cdr(std::vector<uint8_t>{0x00, 0x01, 0, 0, 1, 0, 0, 0, 0}), "");
}

std::string refusal(const std::vector<uint8_t>& bytes) {
  try {
    const std::string_view id = device_id_from_cdr(bytes);
    ADD_FAILURE() << "accepted, device_id '" << id << "'";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DeviceIdFromCdr, RefusesMalformedInputNamingTheProblem) {
  EXPECT_THAT(refusal({}), HasSubstr("0 bytes"));
  EXPECT_THAT(refusal({0x00, 0x01, 0, 0, 4, 0, 0}), HasSubstr("too short"));
  // Length zero: not even the NUL.
  EXPECT_THAT(refusal({0x00, 0x01, 0, 0, 0, 0, 0, 0, 'x'}), HasSubstr("length 0"));
  // Length beyond the buffer, including one that would wrap a 32-bit offset.
  EXPECT_THAT(refusal({0x00, 0x01, 0, 0, 9, 0, 0, 0, 'a', 'b', 'c', 0}), HasSubstr("does not fit"));
  EXPECT_THAT(refusal({0x00, 0x01, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 'a', 0}), HasSubstr("does not fit"));
  // Byte order mistaken: a big-endian length read as little-endian is huge.
  EXPECT_THAT(refusal({0x00, 0x01, 0, 0, 0, 0, 0, 4, 'a', 'b', 'c', 0}), HasSubstr("does not fit"));
  // No terminating NUL where the length says it is.
  EXPECT_THAT(refusal({0x00, 0x01, 0, 0, 3, 0, 0, 0, 'a', 'b', 'c', 0}), HasSubstr("device_id"));
}

TEST(DeviceIdFromCdr, UnsupportedEncapsulationIsNamedInHex) {
  // PL_CDR (mutable types) and D_CDR2 (appendable) carry headers this reader does not parse.
  EXPECT_THAT(refusal({0x00, 0x03, 0, 0, 4, 0, 0, 0, 'a', 'b', 'c', 0}), HasSubstr("encapsulation"));
  EXPECT_THAT(refusal({0x00, 0x09, 0, 0, 4, 0, 0, 0, 'a', 'b', 'c', 0}), HasSubstr("encapsulation"));
  // The message says "0x..." so the value must be spelled in hex.
  EXPECT_THAT(refusal({0x12, 0x34, 0, 0, 4, 0, 0, 0, 'a', 'b', 'c', 0}), HasSubstr("0x1234"));
}

TEST(DeviceIdFromCdr, RandomBytesNeverReadOutsideTheBuffer) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 40), choice(0, 3);
  const uint8_t encapsulations[] = {0x00, 0x01, 0x06, 0x07};
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<uint8_t> bytes(static_cast<size_t>(length(rng)));
    for (auto& b : bytes) b = static_cast<uint8_t>(byte(rng));
    // Mostly valid headers and small lengths, so that the string checks are reached.
    if (bytes.size() >= 2 && i % 4 != 0) {
      bytes[0] = 0;
      bytes[1] = encapsulations[choice(rng)];
    }
    if (bytes.size() >= 8 && i % 2 == 0) {
      const bool le = bytes[1] & 1;
      const uint8_t small = static_cast<uint8_t>(length(rng));
      bytes[4] = le ? small : 0;
      bytes[5] = bytes[6] = 0;
      bytes[7] = le ? 0 : small;
    }
    try {
      const std::string_view id = device_id_from_cdr(bytes);
      ++accepted;
      ASSERT_GE(id.data(), reinterpret_cast<const char*>(bytes.data()) + 8);
      ASSERT_LE(id.data() + id.size() + 1, reinterpret_cast<const char*>(bytes.data() + bytes.size()));
    } catch (const std::invalid_argument&) {
    }
  }
  EXPECT_GT(accepted, 0);  // the generator does reach the accepting path
}

}  // namespace
}  // namespace thermolio::dds
