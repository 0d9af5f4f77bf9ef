// Recorder against what was published: the topics a config selects (an unknown name is refused naming it
// and the known ones), and a recording over real DDS on a private loopback domain: the commands a stand-in
// client publishes come back from the files, decoded, one file per chosen device and none for a device left
// out.
#include "clients/record/Recorder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/Cdr.hpp"
#include "common/dds/Writer.hpp"
#include "common/mcap/McapReader.hpp"
#include "tests/unit/common/dds/LoopbackDomain.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::record {
namespace {

std::vector<std::string> short_names(const std::vector<const dds::TopicSpec*>& specs) {
  std::vector<std::string> out;
  for (const auto* s : specs) out.emplace_back(s->short_name);
  return out;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(RecorderTopics, ByDefaultEveryTopicButTheRawOnes) {
  RecordConfig config;
  const auto names = short_names(Recorder::select_topics(config));
  EXPECT_TRUE(has(names, "pose"));
  EXPECT_TRUE(has(names, "health"));
  EXPECT_FALSE(has(names, "raw/lidar"));
  EXPECT_FALSE(has(names, "raw/thermal"));
  config.include_raw = true;
  const auto with_raw = short_names(Recorder::select_topics(config));
  EXPECT_TRUE(has(with_raw, "raw/lidar"));
  EXPECT_TRUE(has(with_raw, "raw/imu"));
  EXPECT_EQ(with_raw.size(), dds::topic_catalogue().size());
}

TEST(RecorderTopics, ShortAndFullNamesChooseTheSameTopicOnce) {
  RecordConfig config;
  config.topics = {"pose", "thermolio/pose", "health"};
  EXPECT_EQ(short_names(Recorder::select_topics(config)), (std::vector<std::string>{"pose", "health"}));
}

TEST(RecorderTopics, AnUnknownTopicIsRefusedNamingItAndTheKnownOnes) {
  RecordConfig config;
  config.topics = {"pose", "poses"};
  try {
    Recorder::select_topics(config);
    FAIL() << "'poses' was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'poses'"), std::string::npos) << what;
    EXPECT_NE(what.find("pose, "), std::string::npos) << what;
    EXPECT_NE(what.find("raw/lidar"), std::string::npos) << what;
  }
}

TEST(Recorder, RecordsWhatArrivesOneFilePerChosenDevice) {
  test::ScratchDir dir("recorder");
  RecordConfig config;
  config.output_directory = dir.path().string();
  config.file_prefix = "unit";
  config.topics = {"command"};  // reliable and keep-all: every sample published arrives
  config.devices = {"rig-a", "rig-b"};
  config.file_per_device = true;
  config.flush_interval_s = 0.2;
  config.status_interval_s = 0;
  Recorder recorder(config);

  std::atomic<bool> stop{false};
  RecordSummary summary;
  std::thread run([&] { summary = recorder.run(stop); });

  dds::Participant client{dds::ParticipantConfig{}};
  dds::Writer<thermolio_msg_Command> writer(client);
  ASSERT_TRUE(dds::testing::eventually([&] { return writer.matched_readers() >= 1; }));
  std::map<std::string, std::vector<std::string>> sent;  // device -> request ids, in order
  const std::vector<std::string> devices{"rig-a", "rig-b", "rig-c"};
  for (int i = 0; i < 30; ++i) {
    const std::string device = devices[size_t(i) % 3];
    const std::string request = "req-" + std::to_string(i);
    const std::string verb = "status";
    thermolio_msg_Command cmd{};
    cmd.device_id = dds::borrow(device);
    cmd.request_id = dds::borrow(request);
    cmd.verb = dds::borrow(verb);
    cmd.stamp_ns = i;
    writer.write(cmd);
    sent[device].push_back(request);
  }
  // rig-c is left out, so 20 samples are to be recorded; the summary is only read after run() returns.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  stop = true;
  run.join();

  EXPECT_TRUE(summary.failure.empty()) << summary.failure;
  EXPECT_EQ(summary.messages, 20u);
  EXPECT_EQ(summary.messages_per_topic, (std::map<std::string, uint64_t>{{"command", 20}}));
  ASSERT_EQ(summary.files.size(), 2u);
  for (const auto& device : {std::string("rig-a"), std::string("rig-b")}) {
    const auto file = std::find_if(summary.files.begin(), summary.files.end(), [&](const std::string& f) {
      return std::filesystem::path(f).filename().string().rfind("unit-" + device + "-", 0) == 0;
    });
    ASSERT_NE(file, summary.files.end()) << "no file for " << device;
    mcap::McapReader reader(*file);
    EXPECT_TRUE(reader.status().complete());
    std::vector<std::string> got;
    auto cursor = reader.messages();
    while (const mcap::MessageView* m = cursor.next()) {
      EXPECT_EQ(reader.channels().at(m->channel_id).topic, "thermolio/command");
      const auto cmd = dds::decode_cdr<thermolio_msg_Command>(
          std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(m->data.data()), m->data.size()), *file);
      EXPECT_EQ(dds::view(cmd->device_id), device);
      got.emplace_back(dds::view(cmd->request_id));
    }
    EXPECT_EQ(got, sent[device]) << device;
  }
}

}  // namespace
}  // namespace thermolio::record
