// recording_frames (IntrinsicInputs.hpp): the raw/thermal frames a `thermolio-sim --record` or a daemon's
// `calib-capture` wrote, decoded from CDR as the replay does.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "clients/calib/intrinsic/IntrinsicInputs.hpp"
#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapReader.hpp"

namespace thermolio::calib_cli {

void recording_frames(const std::string& path, double every_s, const FrameSink& sink) {
  if (!(every_s >= 0.0)) throw IntrinsicInputError("--every-s must be >= 0");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw IntrinsicInputError("--recording " + path + ": no such file");
  std::size_t frames = 0, used = 0;
  try {
    const mcap::McapReader reader(path);
    const std::string topic(dds::topic_spec(dds::TopicId::RawThermal).name);
    std::vector<std::uint16_t> thermal_channels;
    for (const auto& [id, channel] : reader.channels()) {
      if (channel.topic == topic) thermal_channels.push_back(id);
    }
    if (thermal_channels.empty()) {
      throw IntrinsicInputError(
          "--recording " + path + ": no " + topic +
          " topic (record with thermolio-sim --record or calib capture --procedure intrinsic)");
    }
    std::optional<std::int64_t> next_ns;
    auto cursor = reader.messages();
    cv::Size size;
    while (const mcap::MessageView* m = cursor.next()) {
      if (std::find(thermal_channels.begin(), thermal_channels.end(), m->channel_id) ==
          thermal_channels.end())
        continue;
      ++frames;
      const std::span<const uint8_t> cdr(reinterpret_cast<const uint8_t*>(m->data.data()), m->data.size());
      const std::string what = path + " frame " + std::to_string(frames);
      const auto s = dds::decode_cdr<thermolio_msg_RawThermalFrame>(cdr, what);
      if (next_ns && s->stamp_ns < *next_ns) continue;
      next_ns = s->stamp_ns + static_cast<std::int64_t>(every_s * 1e9);
      const auto px = dds::elements(s->pixels);
      if (std::uint64_t(s->width) * s->height != px.size() || s->width == 0 || s->height == 0) {
        throw IntrinsicInputError(what + ": " + std::to_string(s->width) + "x" + std::to_string(s->height) +
                                  " frame with " + std::to_string(px.size()) + " pixels");
      }
      InputFrame frame;
      frame.name = "frame-" + std::to_string(s->frame_number);
      frame.image = cv::Mat(static_cast<int>(s->height), static_cast<int>(s->width), CV_16UC1);
      std::copy(px.begin(), px.end(), frame.image.ptr<std::uint16_t>());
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
