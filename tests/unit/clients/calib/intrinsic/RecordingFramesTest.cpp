// thermolio-calib intrinsic --recording: raw/thermal frames come out of a recording written here (the layout
// thermolio-record writes) as they went in, one every --every-s, of the chosen camera; a recording of two
// cameras without a choice is refused naming both.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "clients/calib/intrinsic/IntrinsicInputs.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"

namespace thermolio::calib_cli {
namespace {

namespace fs = std::filesystem;

// Ten 6x4 frames 0.1 s apart from rig-a (pixel value 1000 + i) and, when `second_camera`, ten from rig-b
// (5000 + i).
fs::path write_recording(const std::string& name, bool second_camera) {
  const fs::path path =
      fs::temp_directory_path() / ("thermolio-intrinsic-rec-" + std::to_string(::getpid()) + name);
  mcap::McapWriter writer;
  writer.open(path);
  recording::TopicChannels channels(writer);
  const std::string format = "Mono16";
  for (int i = 0; i < 10; ++i) {
    for (const auto& [device, base] :
         std::vector<std::pair<std::string, int>>{{"rig-a", 1000}, {"rig-b", 5000}}) {
      if (device == "rig-b" && !second_camera) continue;
      std::vector<std::uint16_t> pixels(6 * 4, std::uint16_t(base + i));
      thermolio_msg_RawThermalFrame f{};
      f.device_id = dds::borrow(device);
      f.stamp_ns = 2'000'000'000 + std::int64_t(i) * 100'000'000;
      f.frame_number = std::uint64_t(i);
      f.width = 6;
      f.height = 4;
      f.pixel_format = dds::borrow(format);
      f.pixels = dds::borrow_sequence<dds_sequence_uint16>(std::span(pixels));
      channels.write(f, device, f.stamp_ns);
    }
  }
  writer.close();
  return path;
}

std::vector<int> first_pixels(const fs::path& path, double every_s, const std::string& device) {
  std::vector<int> out;
  recording_frames(path.string(), every_s, device, [&](InputFrame&& f) {
    EXPECT_EQ(f.image.type(), CV_16UC1);
    EXPECT_EQ(f.image.cols, 6);
    EXPECT_EQ(f.image.rows, 4);
    out.push_back(f.image.at<std::uint16_t>(3, 5));
  });
  return out;
}

TEST(IntrinsicRecordingFrames, FramesOfTheOnlyCameraEveryInterval) {
  const fs::path path = write_recording("one.mcap", false);
  EXPECT_EQ(first_pixels(path, 0.0, ""),
            (std::vector<int>{1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009}));
  EXPECT_EQ(first_pixels(path, 0.25, ""), (std::vector<int>{1000, 1003, 1006, 1009}));
  EXPECT_THAT([&] { first_pixels(path, 0.0, "rig-b"); },
              ::testing::ThrowsMessage<IntrinsicInputError>(
                  ::testing::HasSubstr("no raw/thermal topic of device 'rig-b'")));
  fs::remove(path);
}

TEST(IntrinsicRecordingFrames, TwoCamerasNeedAChoice) {
  const fs::path path = write_recording("two.mcap", true);
  EXPECT_THAT([&] { first_pixels(path, 0.0, ""); },
              ::testing::ThrowsMessage<IntrinsicInputError>(::testing::HasSubstr(
                  "raw/thermal of 2 devices: rig-a, rig-b (choose one with --recording-device)")));
  EXPECT_EQ(first_pixels(path, 0.5, "rig-b"), (std::vector<int>{5000, 5005}));
  fs::remove(path);
}

}  // namespace
}  // namespace thermolio::calib_cli
