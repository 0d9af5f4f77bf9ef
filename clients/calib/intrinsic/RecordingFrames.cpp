// recording_frames (IntrinsicInputs.hpp): the raw/thermal frames a `thermolio-sim --record` or a daemon's
// `calib-capture` wrote, selected and decoded as every reader of raw topics does
// (common/recording/RawTopics).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "clients/calib/intrinsic/IntrinsicInputs.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/recording/RawTopics.hpp"

namespace thermolio::calib_cli {

void recording_frames(const std::string& path, double every_s, const std::string& device_id,
                      const FrameSink& sink) {
  if (!(every_s >= 0.0)) throw IntrinsicInputError("--every-s must be >= 0");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw IntrinsicInputError("--recording " + path + ": no such file");
  std::size_t frames = 0, used = 0;
  try {
    const mcap::McapReader reader(path);
    const std::set<std::uint16_t> thermal_channels =
        recording::topic_channels(reader, dds::TopicId::RawThermal, device_id);
    if (thermal_channels.empty()) {
      throw IntrinsicInputError(
          "--recording " + path + ": no raw/thermal topic" +
          (device_id.empty() ? "" : " of device '" + device_id + "'") +
          " (record with thermolio-sim --record or calib capture --procedure intrinsic)");
    }
    if (const auto devices = recording::several_devices(reader, thermal_channels, device_id)) {
      throw IntrinsicInputError("--recording " + path + ": raw/thermal of " + *devices +
                                " (choose one with --recording-device)");
    }
    std::optional<std::int64_t> next_ns;
    auto cursor = reader.messages();
    cv::Size size;
    while (const mcap::MessageView* m = cursor.next()) {
      if (!thermal_channels.count(m->channel_id)) continue;
      ++frames;
      const std::string what = path + " frame " + std::to_string(frames);
      const recording::RawThermalView v = recording::decode_raw_thermal(recording::message_bytes(*m), what);
      if (next_ns && v.sample->stamp_ns < *next_ns) continue;
      next_ns = v.sample->stamp_ns + static_cast<std::int64_t>(every_s * 1e9);
      InputFrame frame;
      frame.name = "frame-" + std::to_string(v.sample->frame_number);
      frame.image = cv::Mat(static_cast<int>(v.height), static_cast<int>(v.width), CV_16UC1);
      std::copy(v.pixels.begin(), v.pixels.end(), frame.image.ptr<std::uint16_t>());
      if (size.area() == 0) size = frame.image.size();
      if (frame.image.size() != size)
        throw IntrinsicInputError(what + ": the frame size changed within the recording");
      ++used;
      sink(std::move(frame));
    }
  } catch (const IntrinsicInputError&) {
    throw;
  } catch (const std::exception& e) {
    throw IntrinsicInputError("--recording " + path + ": " + e.what());
  }
  if (used == 0) throw IntrinsicInputError("--recording " + path + ": no raw/thermal frame");
  std::fprintf(stderr, "intrinsic: %zu of %zu raw/thermal frames of %s\n", used, frames, path.c_str());
}

}  // namespace thermolio::calib_cli
