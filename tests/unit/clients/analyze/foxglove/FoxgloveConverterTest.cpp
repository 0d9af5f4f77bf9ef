#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "clients/analyze/foxglove/FoxgloveRecording.hpp"
#include "common/codec/ThermalCloudCodec.hpp"
#include "common/dds/Cdr.hpp"
#include "common/dds/Message.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"

namespace thermolio::analyze::foxglove {
namespace {

constexpr int64_t kT0 = 1'765'000'000'000'000'000;
constexpr int64_t kSecond = 1'000'000'000;

struct Collected {
  std::vector<FoxgloveOutput> all;
  std::vector<const FoxgloveOutput*> on(const std::string& topic) const {
    std::vector<const FoxgloveOutput*> out;
    for (const auto& o : all)
      if (o.topic == topic) out.push_back(&o);
    return out;
  }
};

std::vector<uint8_t> cloud_cdr(const std::string& device, int64_t stamp_ns, bool painted) {
  codec::ThermalCloud c;
  c.position_m = {{1, 2, 3}, {4, 5, 6}};
  if (painted) c.temperature_c = {20, 21};
  const std::vector<uint8_t> draco = codec::encode(c).bytes;
  const std::string frame = "world";
  thermolio_msg_Cloud m{};
  m.device_id = dds::borrow(device);
  m.stamp_ns = stamp_ns;
  m.frame_id = dds::borrow(frame);
  m.body_to_world.rotation.w = 1;
  m.point_count = 2;
  m.has_temperature = painted;
  m.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(draco));
  return dds::encode_cdr(m);
}

std::vector<uint8_t> tile_cdr(const std::string& device, int32_t ix, uint64_t revision, std::size_t voxels) {
  codec::ThermalCloud c;
  for (std::size_t i = 0; i < voxels; ++i)
    c.position_m.push_back({float(ix), float(i), 0}), c.temperature_c.push_back(15);
  const std::vector<uint8_t> draco = codec::encode(c).bytes;
  const std::string session = "s";
  thermolio_msg_MapTile m{};
  m.device_id = dds::borrow(device);
  m.session_id = dds::borrow(session);
  m.tile_ix = ix;
  m.revision = revision;
  m.stamp_ns = kT0;
  m.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(draco));
  return dds::encode_cdr(m);
}

std::vector<uint8_t> pose_cdr(const std::string& device, int64_t stamp_ns, double x) {
  const std::string frame = "map";
  thermolio_msg_Pose m{};
  m.device_id = dds::borrow(device);
  m.stamp_ns = stamp_ns;
  m.frame_id = dds::borrow(frame);
  m.position_m = {x, 0, 0};
  m.orientation = {1, 0, 0, 0};
  return dds::encode_cdr(m);
}

TEST(FoxgloveConverter, SplitsPaintedAndPlainScansAndLimitsTheirRate) {
  FoxgloveConfig config;
  config.lidar_clouds = true;
  config.max_cloud_rate_hz = 2.0;  // one per 0.5 s
  Collected out;
  FoxgloveConverter converter(config, Naming(false),
                              [&](FoxgloveOutput&& o) { out.all.push_back(std::move(o)); });
  for (int i = 0; i < 10; ++i) {  // 10 Hz, painted and plain alternately
    const uint64_t t = uint64_t(kT0 + i * kSecond / 10);
    converter.add("thermolio/cloud", cloud_cdr("rig", int64_t(t), i % 2 == 0), t, t, "m" + std::to_string(i));
  }
  // Painted at 0, 0.2, 0.4, 0.6, 0.8 s -> 0, 0.6 (and 0.4 is < 0.5 after 0); plain at 0.1 .. 0.9 -> 0.1, 0.7.
  ASSERT_EQ(out.on("foxglove/thermal_cloud").size(), 2u);
  ASSERT_EQ(out.on("foxglove/lidar_cloud").size(), 2u);
  EXPECT_EQ(out.on("foxglove/thermal_cloud")[1]->log_time_ns, uint64_t(kT0 + 6 * kSecond / 10));
  EXPECT_EQ(out.on("foxglove/lidar_cloud")[0]->log_time_ns, uint64_t(kT0 + kSecond / 10));
  EXPECT_EQ(out.on("foxglove/thermal_cloud")[0]->schema_name, "foxglove::PointCloud");
  EXPECT_EQ(converter.counts().clouds_over_rate, 6u);
}

TEST(FoxgloveConverter, GrowingMapEveryIntervalAndAtTheLastTile_FinalMapAtTheStart) {
  for (const MapMode mode : {MapMode::Growing, MapMode::Final, MapMode::Off}) {
    FoxgloveConfig config;
    config.map = mode;
    config.map_interval_s = 1.0;
    Collected out;
    FoxgloveConverter converter(config, Naming(false),
                                [&](FoxgloveOutput&& o) { out.all.push_back(std::move(o)); });
    const uint64_t start = uint64_t(kT0 - kSecond);
    converter.add("thermolio/pose", pose_cdr("rig", kT0 - kSecond, 0), start, start, "pose");
    for (int i = 0; i < 6; ++i) {  // a tile every 0.4 s, all new
      const uint64_t t = uint64_t(kT0 + i * 4 * kSecond / 10);
      converter.add("thermolio/map_tile", tile_cdr("rig", i, 1, 10), t, t, "tile");
    }
    converter.finish();
    const auto maps = out.on("foxglove/map");
    if (mode == MapMode::Off) {
      EXPECT_TRUE(maps.empty());
    } else if (mode == MapMode::Final) {
      ASSERT_EQ(maps.size(), 1u);
      EXPECT_EQ(maps[0]->log_time_ns, start) << "the final map stands from the recording's start";
    } else {
      // Tiles at 0, 0.4, .., 2.0 s: maps at 0, 1.2 (first >= 1 s after 0), and the last state at 2.0.
      ASSERT_EQ(maps.size(), 3u);
      EXPECT_EQ(maps[1]->log_time_ns, uint64_t(kT0 + 12 * kSecond / 10));
      EXPECT_EQ(maps[2]->log_time_ns, uint64_t(kT0 + 2 * kSecond));
      EXPECT_GT(maps[2]->cdr.size(), maps[0]->cdr.size());
    }
  }
}

TEST(FoxgloveConverter, SeveralRigsGetPrefixedFramesAndTopics) {
  Collected out;
  FoxgloveConverter converter(FoxgloveConfig{}, Naming(true),
                              [&](FoxgloveOutput&& o) { out.all.push_back(std::move(o)); });
  converter.add("thermolio/pose", pose_cdr("a", kT0, 0), kT0, kT0, "pose a");
  converter.add("thermolio/pose", pose_cdr("b", kT0, 1), kT0, kT0, "pose b");
  EXPECT_EQ(out.on("foxglove/tf").size(), 2u);
  EXPECT_EQ(out.on("foxglove/a/pose").size(), 1u);
  EXPECT_EQ(out.on("foxglove/b/trajectory").size(), 1u);
  EXPECT_EQ(out.on("foxglove/b/pose")[0]->device_id, "b");
}

TEST(FoxgloveConverter, AMessageThatDoesNotDecodeIsBadInputNamingIt) {
  FoxgloveConverter converter(FoxgloveConfig{}, Naming(false), [](FoxgloveOutput&&) {});
  const std::vector<uint8_t> junk{0, 1, 0, 0, 9, 9};
  try {
    converter.add("thermolio/pose", junk, 1, 1, "run.mcap message 5");
    FAIL();
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("run.mcap message 5"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(converter.add("thermolio/raw/imu", junk, 1, 1, "not converted"));
}

// A recording written as the recorder writes it (TopicChannels), with thermal images the daemon does not
// publish yet: the output holds the input's messages byte for byte, and the images with their log times.
TEST(FoxgloveRecording, CopiesEveryMessageAndAddsTheImages) {
  const auto dir = std::filesystem::temp_directory_path() / ("foxglove-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string in = (dir / "in.mcap").string(), out = (dir / "out.mcap").string();
  {
    mcap::McapWriter writer;
    writer.open(in);
    recording::TopicChannels channels(writer);
    const std::string device = "rig", png = "png", raw = "png16";
    const std::vector<uint8_t> bytes{0x89, 'P', 'N', 'G', 1, 2, 3};
    for (int i = 0; i < 3; ++i) {
      thermolio_msg_ThermalImage m{};
      m.device_id = dds::borrow(device);
      m.stamp_ns = kT0 + i;
      m.encoding = dds::borrow(i == 2 ? raw : png);
      m.data = dds::borrow_sequence<dds_sequence_octet>(std::span(bytes));
      channels.write(m, device, kT0 + 10 * i);
    }
    const auto pose = pose_cdr(device, kT0, 1.0);
    channels.write(dds::topic_spec(dds::TopicId::Pose), device, kT0 + 5, kT0 + 4, pose);
    writer.close();
  }
  const RecordingConversion r = convert_recording(in, out, FoxgloveConfig{});
  EXPECT_EQ(r.input_messages, 4u);
  EXPECT_EQ(r.counts.written.at("foxglove/thermal_image"), 2u);
  EXPECT_EQ(r.counts.images_skipped.at("png16"), 1u);

  const mcap::McapReader a(in), b(out);
  std::vector<std::tuple<std::string, uint32_t, uint64_t, uint64_t, std::vector<std::byte>>> original, copied;
  std::map<std::string, std::vector<uint64_t>> foxglove_times;
  for (auto [reader, list] : {std::pair{&a, &original}, std::pair{&b, &copied}}) {
    auto cursor = reader->messages();
    while (const mcap::MessageView* m = cursor.next()) {
      const mcap::Channel& channel = reader->channels().at(m->channel_id);
      const mcap::Schema& schema = reader->schemas().at(channel.schema_id);
      if (schema.name.starts_with("foxglove::")) {
        EXPECT_EQ(schema.encoding, "omgidl");
        EXPECT_EQ(channel.message_encoding, "cdr");
        foxglove_times[channel.topic].push_back(m->log_time_ns);
        continue;
      }
      list->emplace_back(channel.topic, m->sequence, m->log_time_ns, m->publish_time_ns,
                         std::vector<std::byte>(m->data.begin(), m->data.end()));
    }
  }
  EXPECT_EQ(original, copied);
  EXPECT_EQ(foxglove_times["foxglove/thermal_image"],
            (std::vector<uint64_t>{uint64_t(kT0), uint64_t(kT0 + 10)}));
  EXPECT_EQ(foxglove_times["foxglove/pose"], (std::vector<uint64_t>{uint64_t(kT0 + 5)}));

  // The output is refused as an input (it would get a second set), and a missing input names itself.
  EXPECT_THROW(convert_recording(out, (dir / "again.mcap").string(), FoxgloveConfig{}), BadInput);
  EXPECT_FALSE(std::filesystem::exists(dir / "again.mcap"));
  try {
    convert_recording((dir / "missing.mcap").string(), out, FoxgloveConfig{});
    FAIL();
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("missing.mcap: no such file"), std::string::npos);
  }
  EXPECT_TRUE(std::filesystem::exists(out)) << "a failed conversion leaves an earlier output alone";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace thermolio::analyze::foxglove
