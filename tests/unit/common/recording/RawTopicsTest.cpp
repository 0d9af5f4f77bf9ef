// common/recording/RawTopics against recordings written here with TopicChannels (the layout thermolio-record
// and thermolio-sim --record write): channels by topic and device, several cameras named, and raw/thermal
// frames decoded as written or refused with the size that is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "common/mcap/McapWriter.hpp"
#include "common/recording/RawTopics.hpp"
#include "common/recording/TopicChannels.hpp"

namespace thermolio::recording {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

thermolio_msg_RawThermalFrame frame(const std::string& device, std::uint32_t width, std::uint32_t height,
                                    std::vector<std::uint16_t>& pixels) {
  static const std::string format = "Mono16";
  thermolio_msg_RawThermalFrame f{};
  f.device_id = dds::borrow(device);
  f.stamp_ns = 1'000'000'000;
  f.frame_number = 7;
  f.width = width;
  f.height = height;
  f.pixel_format = dds::borrow(format);
  f.pixels = dds::borrow_sequence<dds_sequence_uint16>(std::span(pixels));
  return f;
}

class RawTopicsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() / ("thermolio-raw-topics-" + std::to_string(::getpid()) + ".mcap");
    mcap::McapWriter writer;
    writer.open(path_);
    TopicChannels channels(writer);
    const std::string a = "rig-a", b = "rig-b";
    std::vector<std::uint16_t> pixels(8 * 4, 1234);
    channels.write(frame(a, 8, 4, pixels), a, 10);
    channels.write(frame(b, 8, 4, pixels), b, 11);
    thermolio_msg_RawImu imu{};
    imu.device_id = dds::borrow(a);
    channels.write(imu, a, 12);
    writer.close();
  }
  void TearDown() override { fs::remove(path_); }
  fs::path path_;
};

TEST_F(RawTopicsTest, ChannelsAreSelectedByTopicAndDevice) {
  const mcap::McapReader reader(path_);
  const auto thermal = topic_channels(reader, dds::TopicId::RawThermal, "");
  const auto thermal_a = topic_channels(reader, dds::TopicId::RawThermal, "rig-a");
  EXPECT_EQ(thermal.size(), 2u);
  ASSERT_EQ(thermal_a.size(), 1u);
  EXPECT_TRUE(thermal.count(*thermal_a.begin()));
  EXPECT_EQ(reader.channels().at(*thermal_a.begin()).metadata.at("device_id"), "rig-a");
  EXPECT_EQ(topic_channels(reader, dds::TopicId::RawImu, "rig-a").size(), 1u);
  EXPECT_TRUE(topic_channels(reader, dds::TopicId::RawImu, "rig-b").empty());
  EXPECT_TRUE(topic_channels(reader, dds::TopicId::RawLidar, "").empty());
  EXPECT_TRUE(topic_channels(reader, dds::TopicId::RawThermal, "rig-c").empty());

  mcap::Channel bare;
  bare.topic = "raw/thermal";
  EXPECT_TRUE(device_matches(bare, ""));
  EXPECT_FALSE(device_matches(bare, "rig-a"));
}

TEST_F(RawTopicsTest, SeveralCamerasAreNamedUnlessOneIsChosen) {
  const mcap::McapReader reader(path_);
  const auto thermal = topic_channels(reader, dds::TopicId::RawThermal, "");
  const auto several = several_devices(reader, thermal, "");
  ASSERT_TRUE(several.has_value());
  EXPECT_EQ(*several, "2 devices: rig-a, rig-b");
  // A chosen device, or one camera in the file: nothing to say.
  EXPECT_FALSE(several_devices(reader, thermal, "rig-a").has_value());
  EXPECT_FALSE(
      several_devices(reader, topic_channels(reader, dds::TopicId::RawThermal, "rig-b"), "").has_value());
}

TEST_F(RawTopicsTest, ThermalFramesDecodeAsWritten) {
  const mcap::McapReader reader(path_);
  const auto thermal_b = topic_channels(reader, dds::TopicId::RawThermal, "rig-b");
  auto cursor = reader.messages();
  int seen = 0;
  while (const mcap::MessageView* m = cursor.next()) {
    if (!thermal_b.count(m->channel_id)) continue;
    const RawThermalView v = decode_raw_thermal(message_bytes(*m), "message");
    EXPECT_EQ(v.width, 8u);
    EXPECT_EQ(v.height, 4u);
    ASSERT_EQ(v.pixels.size(), 32u);
    EXPECT_EQ(v.pixels[31], 1234);
    EXPECT_EQ(v.sample->frame_number, 7u);
    EXPECT_EQ(dds::view(v.sample->device_id), "rig-b");
    ++seen;
  }
  EXPECT_EQ(seen, 1);
}

TEST(RawThermalDecode, SizesThatAreNotThePixelCountAreRefusedByName) {
  const auto refused = [](std::uint32_t w, std::uint32_t h, std::size_t n) {
    std::vector<std::uint16_t> pixels(n, 100);
    const auto cdr = dds::encode_cdr(frame("rig-a", w, h, pixels));
    try {
      decode_raw_thermal(cdr, "f.mcap message 3");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(5, 4, 32), "f.mcap message 3: 5x4 frame with 32 pixels");
  EXPECT_EQ(refused(0, 0, 0), "f.mcap message 3: 0x0 frame with 0 pixels");
  EXPECT_EQ(refused(0, 4, 0), "f.mcap message 3: 0x4 frame with 0 pixels");
  // A side beyond any camera, even with the pixels to match.
  EXPECT_EQ(refused(kMaxRecordedImageSidePx + 1, 1, kMaxRecordedImageSidePx + 1),
            "f.mcap message 3: 16385x1 frame with 16385 pixels");
  EXPECT_EQ(refused(kMaxRecordedImageSidePx, 1, kMaxRecordedImageSidePx), "accepted");
  EXPECT_EQ(refused(8, 4, 32), "accepted");

  const std::vector<std::uint8_t> garbage{0, 1, 0, 0, 0xff, 0xff, 0xff, 0x7f};
  EXPECT_THAT([&] { decode_raw_thermal(garbage, "f.mcap message 9"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("f.mcap message 9")));
}

}  // namespace
}  // namespace thermolio::recording
