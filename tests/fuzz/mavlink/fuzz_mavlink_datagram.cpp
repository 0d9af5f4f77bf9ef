// Every datagram the MAVLink IMU port can receive goes through here: parse_datagram, then each frame as the
// message its id names. Whatever decodes must re-encode without loss. Any exception other than MessageError,
// and any sanitizer report, is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "common/mavlink/MavlinkFrame.hpp"
#include "common/mavlink/MavlinkMessages.hpp"

namespace {

using namespace thermolio::mavlink;

template <typename Message>
void try_message(const Frame& frame) {
  if (frame.message_id != Message::kId) return;
  try {
    const Message m = decode<Message>(frame.payload);
    const Bytes full = encode(m);
    // The full payload starts with what arrived (a v2 payload is cut only of trailing zeros).
    for (std::size_t i = 0; i < frame.payload.size(); ++i) {
      if (full[i] != frame.payload[i]) std::abort();
    }
    (void)encode_v2(Message::kId, full, frame.sequence, frame.system_id, frame.component_id);
  } catch (const MessageError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const DatagramFrames d = parse_datagram(ByteSpan(reinterpret_cast<const std::byte*>(data), size));
  for (const Frame& f : d.frames) {
    try_message<Heartbeat>(f);
    try_message<SystemTime>(f);
    try_message<ScaledImu>(f);
    try_message<RawImu>(f);
    try_message<HighresImu>(f);
    try_message<Timesync>(f);
  }
  return 0;
}
