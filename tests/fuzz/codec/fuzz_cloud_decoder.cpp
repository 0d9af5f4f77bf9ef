// libFuzzer target for thermolio::codec::decode(). Each input is tried two ways:
//   1. as a whole message, so the container checks (magic, version, lengths, CRC, limits) are fuzzed;
//   2. as [selector byte][Draco stream] wrapped in a valid container with a correct CRC and the point count
//      the stream itself claims, so that the Draco pre-check and Draco's own decoder see hostile streams
//      (selector bits 0-2: temperature, intensity, time; bit 3: kd-tree method; bit 4: all voxel statistics).
// Anything but a CodecError or a self-consistent cloud is a bug: another exception escapes and aborts,
// and ASan/UBSan catch the rest. The codec sources are compiled into this target (see CMakeLists.txt) so
// that libFuzzer sees their coverage; libdraco itself is the uninstrumented Debian build.
#include <cstddef>
#include <cstdint>
#include <span>

#include "common/codec/CloudAttributes.hpp"
#include "common/codec/CloudContainer.hpp"
#include "common/codec/ThermalCloudCodec.hpp"

namespace {

using namespace thermolio::codec;

// Keeps every run small and fast: Draco needs ~100 B per point while decoding.
constexpr std::uint32_t kFuzzMaxPointCount = 1u << 16;
constexpr std::uint8_t kSelectorScanAttributes = 0x07;
constexpr std::uint8_t kSelectorKdTree = 0x08;
constexpr std::uint8_t kSelectorVoxelStatistics = 0x10;
// Offset of num_points in a Draco point-cloud stream: "DRACO", 2 version bytes, type, method, u16 flags.
constexpr std::size_t kDracoNumPointsOffset = 11;

void decode_and_check(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
  try {
    const ThermalCloud cloud = decode(bytes, options);
    const std::size_t n = cloud.size();
    const bool consistent = n <= options.max_point_count &&
                            (cloud.temperature_c.empty() || cloud.temperature_c.size() == n) &&
                            (cloud.intensity.empty() || cloud.intensity.size() == n) &&
                            (cloud.time_s.empty() || cloud.time_s.size() == n) &&
                            (cloud.temperature_std_c.empty() || cloud.temperature_std_c.size() == n) &&
                            (cloud.temperature_min_c.empty() || cloud.temperature_min_c.size() == n) &&
                            (cloud.temperature_max_c.empty() || cloud.temperature_max_c.size() == n) &&
                            (cloud.observations.empty() || cloud.observations.size() == n) &&
                            (cloud.first_time_s.empty() || cloud.first_time_s.size() == n) &&
                            (cloud.last_time_s.empty() || cloud.last_time_s.size() == n) &&
                            (cloud.voxel_size_m.empty() || cloud.voxel_size_m.size() == n);
    if (!consistent) __builtin_trap();
  } catch (const CodecError&) {
    // The expected outcome for almost every input.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  DecodeOptions options;
  options.max_point_count = kFuzzMaxPointCount;
  const std::span<const std::uint8_t> input(data, size);
  decode_and_check(input, options);

  if (size < 2) return 0;
  const std::uint8_t selector = data[0];
  const std::span<const std::uint8_t> stream = input.subspan(1);
  ContainerHeader header;
  header.attribute_flags =
      static_cast<std::uint16_t>((selector & kSelectorScanAttributes) |
                                 ((selector & kSelectorVoxelStatistics) != 0 ? kVoxelStatisticsFlags : 0));
  header.method = (selector & kSelectorKdTree) != 0 ? DracoMethod::kKdTree : DracoMethod::kSequential;
  header.point_count = 1;
  if (stream.size() >= kDracoNumPointsOffset + 4) {
    header.point_count = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      header.point_count |= static_cast<std::uint32_t>(stream[kDracoNumPointsOffset + i]) << (8 * i);
    }
    if (header.point_count == 0) header.point_count = 1;  // an empty cloud has no payload at all
  }
  decode_and_check(write_container(header, stream), options);
  return 0;
}
