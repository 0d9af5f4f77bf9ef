// McapSink against what it was given: every sample written comes back once, in order, with its bytes, topic
// and device, from files that each open on their own (each part carries its own schemas and channels), and
// the parts start where the size or duration limit says.
#include "clients/record/McapSink.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "common/mcap/McapReader.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::record {
namespace {

namespace fs = std::filesystem;

// A payload that names its message: a CDR encapsulation header, the index, then filler of a byte that
// depends on the index (so a part boundary that lost or doubled a message shows in the bytes).
std::vector<uint8_t> payload(uint32_t index, size_t size) {
  std::vector<uint8_t> out(size, uint8_t(index * 37 + 11));
  out[0] = 0x00;
  out[1] = 0x01;
  out[2] = out[3] = 0x00;
  for (int i = 0; i < 4; ++i) out[4 + i] = uint8_t(index >> (8 * i));
  return out;
}

mcap::WriterOptions uncompressed() {
  mcap::WriterOptions o;
  o.compression = mcap::Compression::None;  // sizes on disk follow the payloads: the size limit is checkable
  o.chunk_size_bytes = 8 * 1024;
  o.fsync_on_chunk_close = false;
  return o;
}

std::vector<uint8_t> bytes_of(mcap::ByteSpan data) {
  const auto* p = reinterpret_cast<const uint8_t*>(data.data());
  return std::vector<uint8_t>(p, p + data.size());
}

struct ReadBack {
  std::string topic;
  std::string device;
  uint64_t log_time_ns;
  std::vector<uint8_t> data;
};

std::vector<ReadBack> read_all(const fs::path& file) {
  mcap::McapReader reader(file);
  EXPECT_TRUE(reader.status().complete()) << file << ": " << reader.status().summary_error << " "
                                          << reader.status().data_error;
  std::vector<ReadBack> out;
  auto cursor = reader.messages();
  while (const mcap::MessageView* m = cursor.next()) {
    const mcap::Channel& ch = reader.channels().at(m->channel_id);
    const auto dev = ch.metadata.find("device_id");
    out.push_back({ch.topic, dev == ch.metadata.end() ? "" : dev->second, m->log_time_ns,
                   bytes_of(m->data)});
  }
  EXPECT_TRUE(cursor.error().empty()) << cursor.error();
  return out;
}

TEST(McapSink, SplitsBySizeAndEveryPartReadsBackWhatWasWritten) {
  test::ScratchDir dir("mcap-sink");
  const auto& pose = dds::topic_spec(dds::TopicId::Pose);
  constexpr uint32_t kMessages = 120;
  constexpr size_t kPayload = 1000;
  constexpr uint64_t kSplit = 16 * 1024;
  std::vector<fs::path> files;
  uint64_t sink_bytes = 0;
  {
    McapSink sink(dir / "rec", uncompressed(), SinkLimits{kSplit, 0});
    for (uint32_t i = 0; i < kMessages; ++i) {
      const auto p = payload(i, kPayload);
      sink.write(pose, "rig-a", 1'000'000'000LL + i, 1'000'000'000LL + i, p);
    }
    sink.close();
    EXPECT_EQ(sink.messages(), kMessages);
    files = sink.files();
    sink_bytes = sink.bytes();
  }
  // 120 kB of payload in parts of at most 16 kB of data: at least 8 parts, numbered from 000.
  ASSERT_GE(files.size(), kMessages * kPayload / kSplit);
  uint64_t on_disk = 0;
  for (size_t k = 0; k < files.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "rec-%03zu.mcap", k);
    EXPECT_EQ(files[k], dir / name);
    on_disk += fs::file_size(files[k]);
  }
  EXPECT_EQ(sink_bytes, on_disk) << "bytes() is not what the parts hold";

  uint32_t next = 0;
  for (const auto& file : files) {
    const auto messages = read_all(file);
    EXPECT_FALSE(messages.empty()) << file << " holds no message";
    // The data a part holds stays within the limit (the summary written at close comes on top).
    uint64_t data = 0;
    for (const auto& m : messages) data += m.data.size();
    EXPECT_LE(data, kSplit) << file;
    for (const auto& m : messages) {
      EXPECT_EQ(m.topic, pose.name);
      EXPECT_EQ(m.device, "rig-a");
      EXPECT_EQ(m.log_time_ns, 1'000'000'000ULL + next);
      EXPECT_EQ(m.data, payload(next, kPayload)) << "message " << next << " in " << file;
      ++next;
    }
  }
  EXPECT_EQ(next, kMessages);
}

TEST(McapSink, WithoutLimitsEverythingGoesToOneFileWithAChannelPerDevice) {
  test::ScratchDir dir("mcap-sink");
  const auto& pose = dds::topic_spec(dds::TopicId::Pose);
  const auto& health = dds::topic_spec(dds::TopicId::Health);
  McapSink sink(dir / "all", uncompressed(), SinkLimits{});
  for (uint32_t i = 0; i < 30; ++i) {
    sink.write(pose, i % 2 ? "rig-b" : "rig-a", 100 + i, 100 + i, payload(i, 200));
    if (i % 10 == 0) sink.write(health, "rig-a", 100 + i, 100 + i, payload(1000 + i, 64));
  }
  sink.close();
  ASSERT_EQ(sink.files().size(), 1u);
  EXPECT_EQ(sink.messages(), 33u);

  mcap::McapReader reader(sink.files()[0]);
  ASSERT_TRUE(reader.status().complete());
  std::map<std::pair<std::string, std::string>, uint64_t> counts;  // (topic, device) -> messages
  for (const auto& [id, count] : reader.statistics().channel_message_counts) {
    const auto& ch = reader.channels().at(id);
    counts[{ch.topic, ch.metadata.at("device_id")}] += count;
  }
  const std::map<std::pair<std::string, std::string>, uint64_t> expected{
      {{std::string(pose.name), "rig-a"}, 15}, {{std::string(pose.name), "rig-b"}, 15},
      {{std::string(health.name), "rig-a"}, 3}};
  EXPECT_EQ(counts, expected);
  EXPECT_EQ(reader.channels().size(), 3u) << "one channel per (topic, device)";
}

TEST(McapSink, StartsANewPartOnceTheDurationHasPassed) {
  test::ScratchDir dir("mcap-sink");
  const auto& pose = dds::topic_spec(dds::TopicId::Pose);
  constexpr auto kDuration = std::chrono::milliseconds(50);
  McapSink sink(dir / "timed", uncompressed(),
                SinkLimits{0, std::chrono::duration_cast<std::chrono::nanoseconds>(kDuration).count()});
  sink.write(pose, "rig-a", 1, 1, payload(0, 100));
  std::this_thread::sleep_for(kDuration + std::chrono::milliseconds(30));
  sink.write(pose, "rig-a", 2, 2, payload(1, 100));
  sink.close();
  ASSERT_EQ(sink.files().size(), 2u);
  const auto first = read_all(sink.files()[0]);
  const auto second = read_all(sink.files()[1]);
  ASSERT_EQ(first.size(), 1u);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(first[0].data, payload(0, 100));
  EXPECT_EQ(second[0].data, payload(1, 100));
  EXPECT_EQ(second[0].topic, pose.name) << "the new part registers its channel again";
}

}  // namespace
}  // namespace thermolio::record
