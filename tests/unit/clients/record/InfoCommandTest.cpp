// `thermolio-record info` against a recording of known content, written here with the plain MCAP writer and
// the recording layout (recording::TopicChannels), not with the recorder under test: the counts per device
// and topic, the time range, and the verdicts for a file cut short (readable, exit 1) and one that is not
// MCAP at all (exit 2, named).
#include "clients/record/InfoCommand.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::record {
namespace {

namespace fs = std::filesystem;

constexpr int64_t kStartNs = 1'766'000'000'000'000'000LL;

std::vector<uint8_t> cdr_stub() { return {0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4}; }

mcap::WriterOptions options() {
  mcap::WriterOptions o;
  o.fsync_on_chunk_close = false;
  return o;
}

// rig-a: 3 poses and 2 health samples; rig-b: 4 poses; one sample every 10 ms from kStartNs.
void write_known(recording::TopicChannels& channels, int first, int count) {
  const auto& pose = dds::topic_spec(dds::TopicId::Pose);
  const auto& health = dds::topic_spec(dds::TopicId::Health);
  struct Entry {
    const dds::TopicSpec* topic;
    const char* device;
  };
  const std::vector<Entry> order{{&pose, "rig-a"}, {&pose, "rig-b"}, {&health, "rig-a"}, {&pose, "rig-b"},
                                 {&pose, "rig-a"}, {&pose, "rig-b"}, {&health, "rig-a"}, {&pose, "rig-a"},
                                 {&pose, "rig-b"}};
  for (int i = first; i < first + count; ++i) {
    const int64_t t = kStartNs + i * 10'000'000LL;
    channels.write(*order[size_t(i)].topic, order[size_t(i)].device, t, t, cdr_stub());
  }
}

nlohmann::json info_json(const std::vector<std::string>& files, int& status) {
  std::ostringstream out;
  status = print_info(files, true, out);
  return nlohmann::json::parse(out.str());
}

TEST(InfoCommand, SummarisesAClosedRecordingByDeviceAndTopic) {
  test::ScratchDir dir("record-info");
  const std::string file = dir.file("known.mcap");
  {
    mcap::McapWriter writer;
    writer.open(file, options());
    recording::TopicChannels channels(writer);
    write_known(channels, 0, 9);
    writer.close();
  }
  int status = -1;
  const auto all = info_json({file}, status);
  EXPECT_EQ(status, 0);
  ASSERT_EQ(all.size(), 1u);
  const auto& info = all[0];
  EXPECT_EQ(info["file"], file);
  EXPECT_EQ(info["complete"], true);
  EXPECT_EQ(info["read_from"], "summary");
  EXPECT_EQ(info["messages"], 9);
  EXPECT_EQ(info["start_time_ns"], kStartNs);
  EXPECT_EQ(info["end_time_ns"], kStartNs + 8 * 10'000'000LL);
  EXPECT_EQ(info["topics"], (nlohmann::json{{"thermolio/pose", 7}, {"thermolio/health", 2}}));
  EXPECT_EQ(info["devices"], (nlohmann::json{{"rig-a", {{"thermolio/pose", 3}, {"thermolio/health", 2}}},
                                             {"rig-b", {{"thermolio/pose", 4}}}}));

  // The text form says the same to a person: both devices with their counts, the span of 80 ms.
  std::ostringstream text;
  EXPECT_EQ(print_info({file}, false, text), 0);
  const std::string s = text.str();
  EXPECT_NE(s.find("complete (closed cleanly)"), std::string::npos) << s;
  EXPECT_NE(s.find("messages: 9 in"), std::string::npos) << s;
  EXPECT_NE(s.find("devices:  2"), std::string::npos) << s;
  EXPECT_NE(s.find("(0.08 s)"), std::string::npos) << s;
  EXPECT_NE(s.find("    rig-b\n      thermolio/pose"), std::string::npos) << s;
}

TEST(InfoCommand, AFileCutShortIsReadUpToItsLastFlushAndExitsOne) {
  test::ScratchDir dir("record-info");
  const std::string whole = dir.file("whole.mcap");
  const std::string cut = dir.file("cut.mcap");
  {
    mcap::McapWriter writer;
    writer.open(whole, options());
    recording::TopicChannels channels(writer);
    write_known(channels, 0, 5);
    writer.flush();  // the first five are on disk in a closed chunk; a crash now loses only what follows
    fs::copy_file(whole, cut);
    write_known(channels, 5, 4);
    writer.close();
  }
  int status = -1;
  const auto all = info_json({whole, cut}, status);
  EXPECT_EQ(status, 1) << "one file of the two was cut short";
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0]["complete"], true);
  EXPECT_EQ(all[1]["complete"], false);
  EXPECT_EQ(all[1]["read_from"], "scan");
  EXPECT_EQ(all[1]["messages"], 5);
  EXPECT_EQ(all[1]["devices"], (nlohmann::json{{"rig-a", {{"thermolio/pose", 2}, {"thermolio/health", 1}}},
                                               {"rig-b", {{"thermolio/pose", 2}}}}));
}

TEST(InfoCommand, AFileThatIsNotMcapIsNamedAndExitsTwo) {
  test::ScratchDir dir("record-info");
  const std::string file = dir.file("notes.mcap");
  std::ofstream(file) << "not a recording\n";
  int status = -1;
  const auto all = info_json({file}, status);
  EXPECT_EQ(status, 2);
  ASSERT_EQ(all.size(), 1u);
  ASSERT_TRUE(all[0].contains("error"));
  EXPECT_NE(all[0]["error"].get<std::string>().find("notes.mcap"), std::string::npos) << all[0]["error"];
  EXPECT_FALSE(all[0].contains("messages"));
}

}  // namespace
}  // namespace thermolio::record
