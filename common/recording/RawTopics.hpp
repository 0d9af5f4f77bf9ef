#pragma once
// Reading the raw sensor topics back out of a recording (the other half of TopicChannels): which channels
// carry a topic for a device, and a raw/thermal message decoded with its image size checked. Every reader of
// raw topics — the daemon's --replay, its LiDAR-model probe, the calibration capture and thermolio-calib's
// recording inputs — selects channels and checks frames through here, so they agree on what a device's
// stream is and on what counts as a malformed frame.
#include <cstdint>
#include <optional>
#include <set>
#include <span>
#include <string>

#include "common/dds/Cdr.hpp"
#include "common/dds/Message.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapReader.hpp"

namespace thermolio::recording {

// Whether `channel` was recorded for `device_id` (its metadata's device_id); an empty device_id matches
// every channel.
bool device_matches(const mcap::Channel& channel, const std::string& device_id);

// The ids of the channels that carry `topic` for `device_id` (empty: every device).
std::set<std::uint16_t> topic_channels(const mcap::McapReader& reader, dds::TopicId topic,
                                       const std::string& device_id);

// When no device was chosen (`device_id` empty) and `channels` were recorded for more than one device, the
// devices as a user should read them ("2 devices: rig-a, rig-b"); otherwise nothing. A calibration reads one
// camera (and one LiDAR): frames of two rigs averaged or fitted together would be wrong without a sign.
std::optional<std::string> several_devices(const mcap::McapReader& reader,
                                           const std::set<std::uint16_t>& channels,
                                           const std::string& device_id);

// A message's bytes (encapsulation header + CDR) as decode_cdr takes them.
std::span<const std::uint8_t> message_bytes(const mcap::MessageView& message);

// The largest image side accepted from a recording: far beyond any thermal camera, small enough that
// width * height fits an int for OpenCV.
inline constexpr std::uint32_t kMaxRecordedImageSidePx = 16384;

// A decoded raw/thermal sample; `pixels` views its buffer (row-major, width x height DN) in place.
struct RawThermalView {
  dds::Owned<thermolio_msg_RawThermalFrame> sample;
  std::span<const std::uint16_t> pixels;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

// Decodes one raw/thermal message. Throws std::invalid_argument naming `what` when the CDR is malformed or
// the frame's size is zero, larger than kMaxRecordedImageSidePx, or not its pixel count.
RawThermalView decode_raw_thermal(std::span<const std::uint8_t> cdr, const std::string& what);

}  // namespace thermolio::recording
