// What `thermolio-daemon --replay` does with each message of a recording, on arbitrary bytes: CDR to a raw
// sample (decode_cdr validates through Cyclone's normalize step before it deserialises), then a raw/lidar
// packet through the Livox parser. Any exception other than the documented ones, and any sanitizer report,
// is a bug. The first input byte picks the type, the rest is the serialized sample.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "common/dds/Cdr.hpp"
#include "common/livox/DataPacket.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace thermolio;
  if (size < 1) return 0;
  const std::span<const uint8_t> cdr(data + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0: {
        const auto s = dds::decode_cdr<thermolio_msg_RawLidarPacket>(cdr, "fuzz");
        const auto bytes = dds::elements(s->packet);
        try {
          (void)livox::parse_data_packet({reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()},
                                         livox::kAviaPointIntervalNs);
        } catch (const livox::ProtocolError&) {
        }
        // What decoded re-encodes and decodes to the same packet.
        const auto again = dds::decode_cdr<thermolio_msg_RawLidarPacket>(dds::encode_cdr(*s), "fuzz again");
        if (again->packet._length != s->packet._length) __builtin_trap();
        break;
      }
      case 1:
        (void)dds::decode_cdr<thermolio_msg_RawImu>(cdr, "fuzz");
        break;
      default: {
        const auto s = dds::decode_cdr<thermolio_msg_RawThermalFrame>(cdr, "fuzz");
        (void)dds::view(s->pixel_format);
        break;
      }
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
