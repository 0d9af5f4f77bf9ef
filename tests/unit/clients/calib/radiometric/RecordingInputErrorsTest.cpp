// thermolio-calib radiometric --recording, the two kinds of bad frame: a malformed message is counted and
// skipped, a frame whose size differs from the frames before it (two cameras on the topic) stops the read
// with its own exception type (MixedFrameSizesError), naming the message and both sizes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "clients/calib/radiometric/RecordingInput.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"

namespace thermolio::calib_cli {
namespace {

namespace fs = std::filesystem;

struct Frame {
  std::uint32_t width, height;
  std::size_t pixel_count;  // width * height for a well-formed frame
};

// One device's raw/thermal frames 0.1 s apart, from t = 2 s.
fs::path write_recording(const std::string& name, const std::vector<Frame>& frames) {
  const fs::path path =
      fs::temp_directory_path() / ("thermolio-radiometric-rec-" + std::to_string(::getpid()) + name);
  mcap::McapWriter writer;
  writer.open(path);
  recording::TopicChannels channels(writer);
  const std::string device = "rig-a", format = "Mono16";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::vector<std::uint16_t> pixels(frames[i].pixel_count, std::uint16_t(1000 + i));
    thermolio_msg_RawThermalFrame f{};
    f.device_id = dds::borrow(device);
    f.stamp_ns = 2'000'000'000 + std::int64_t(i) * 100'000'000;
    f.frame_number = std::uint64_t(i);
    f.width = frames[i].width;
    f.height = frames[i].height;
    f.pixel_format = dds::borrow(format);
    f.pixels = dds::borrow_sequence<dds_sequence_uint16>(std::span(pixels));
    channels.write(f, device, f.stamp_ns);
  }
  writer.close();
  return path;
}

// One window over the frames (0 .. 0.3 s from the first message), covered whole.
RecordingInputSummary read(const fs::path& path) {
  const std::vector<ScheduleWindow> schedule{{0.0, 0.4, 30.0, std::nullopt, std::nullopt}};
  RecordingInputConfig config;
  config.bin_s = 0.5;
  return read_recording_set_points(path.string(), schedule, config,
                                   [](calib::SetPointCapture, const ScheduleWindow&) {});
}

TEST(RadiometricRecordingInput, AMalformedFrameIsCountedAndSkipped) {
  const fs::path path = write_recording("malformed.mcap", {{6, 4, 24}, {6, 4, 10}, {6, 4, 24}, {6, 4, 24}});
  const RecordingInputSummary summary = read(path);
  EXPECT_EQ(summary.thermal_messages, 4u);
  EXPECT_EQ(summary.malformed, 1u);
  EXPECT_EQ(summary.frames_used, 3u);
  fs::remove(path);
}

TEST(RadiometricRecordingInput, AFrameOfAnotherSizeStopsTheReadWithItsOwnType) {
  const fs::path path = write_recording("mixed.mcap", {{6, 4, 24}, {6, 4, 24}, {8, 4, 32}, {6, 4, 24}});
  EXPECT_THAT([&] { read(path); }, ::testing::ThrowsMessage<MixedFrameSizesError>(
                                       ::testing::AllOf(::testing::HasSubstr(path.string() + " message "),
                                                        ::testing::HasSubstr("a 8x4 frame among 6x4"))));
  // Still a std::invalid_argument, as the command's callers catch.
  EXPECT_THROW(read(path), std::invalid_argument);
  fs::remove(path);
}

}  // namespace
}  // namespace thermolio::calib_cli
