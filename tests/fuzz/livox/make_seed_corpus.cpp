// Writes the seed corpus of fuzz_livox_packets: one valid frame of each typed message and one data packet of
// each data type. Usage: fuzz_livox_make_seeds OUT_DIR
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/livox/Commands.hpp"
#include "common/livox/DataPacket.hpp"
#include "tests/fuzz/SeedCorpus.hpp"

using namespace thermolio::livox;

namespace {

void write(const std::filesystem::path& dir, const std::string& name, const Bytes& bytes) {
  thermolio::fuzz::write_seed_file(dir / name, bytes);
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<std::filesystem::path> corpus = thermolio::fuzz::seed_corpus_dir(argc, argv);
  if (!corpus) return 2;
  const std::filesystem::path& dir = *corpus;
  write(dir, "broadcast", encode_message(BroadcastMessage{"3GGDJ6K00100011", 6, 0}, 0));
  write(dir, "handshake", encode_message(HandshakeRequest{{192, 168, 1, 50}, 55501, 56501, 57501}, 1));
  write(dir, "handshake_ack", encode_message(HandshakeAck{0}, 1));
  write(dir, "heartbeat", encode_message(HeartbeatRequest{}, 2));
  write(dir, "heartbeat_ack", encode_message(HeartbeatAck{0, 1, 0, 0x200}, 2));
  write(dir, "device_info_ack", encode_message(DeviceInfoAck{0, {3, 8, 0, 0}}, 3));
  write(dir, "start_sampling", encode_message(StartStopSamplingRequest{true}, 4));
  write(dir, "abnormal_status", encode_message(AbnormalStatusPush{0x80000011u}, 5));
  write(dir, "imu_freq_set", encode_message(SetImuPushFrequencyRequest{kImuPush200Hz}, 6));
  write(dir, "imu_freq_get_ack", encode_message(GetImuPushFrequencyAck{0, kImuPush200Hz}, 7));
  for (std::uint8_t t = 0; t < 7; ++t) {
    DataPacketHeader h;
    h.data_type = t;
    h.timestamp_type = t == 3 ? static_cast<std::uint8_t>(TimestampType::kGpsUtc) : 0;
    h.timestamp_raw = t == 3 ? (24u | (2u << 8) | (29u << 16) | (13u << 24)) : 123456789;
    const DataTypeLayout layout = *layout_of(t);
    const std::size_t n = layout.firings * layout.returns;
    Bytes packet;
    if (t == 6) {
      packet = encode_data_packet(h, ImuSample{0.1f, 0.2f, 0.3f, 0, 0, 1});
    } else if (t % 2 == 0) {
      std::vector<CartesianSample> s(n, CartesianSample{1000, -2000, 3000, 50, 16});
      packet = encode_data_packet(h, s);
    } else {
      std::vector<SphericalSample> s(n, SphericalSample{10000, 9000, 4500, 50, 16});
      packet = encode_data_packet(h, s);
    }
    write(dir, "data_type_" + std::to_string(t), packet);
  }
  return 0;
}
