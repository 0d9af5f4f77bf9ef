// libFuzzer target for thermolio::fusion::load_map_from_bytes(). Each input is tried two ways:
//   1. as it is, so the framing checks (magic, version, lengths, CRCs) are fuzzed;
//   2. with every CRC recomputed (header, then each section the lengths delimit), so that the checks behind
//      the CRCs (configuration, session table, tile and voxel records) see hostile values too.
// Anything but a std::runtime_error or a self-consistent map is a bug: another exception escapes and
// aborts, ASan/UBSan catch the rest. A loaded map is walked and extended, so restored state that passed the
// checks but breaks the map's invariants shows up here rather than in the daemon.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "common/fusion/ThermalMapFile.hpp"
#include "common/util/Crc32.hpp"
#include "common/util/LittleEndian.hpp"

namespace {

using namespace thermolio::fusion;

void load_and_check(std::span<const std::uint8_t> bytes) {
  try {
    ThermalVoxelMap map = load_map_from_bytes(bytes, "fuzz");
    std::size_t seen = 0;
    map.for_each_voxel([&](const VoxelRecord& r) {
      if (r.session_index >= map.sessions().size() || r.observations == 0) __builtin_trap();
      ++seen;
    });
    if (seen != map.voxel_count()) __builtin_trap();
    for (const TileKey& k : map.take_changed_tiles()) {
      if (map.tile_voxels(k).size() != map.tile_voxel_count(k)) __builtin_trap();
    }
    map.add({0.5f, 0.5f, 0.5f}, 20.0f, 1.0f, 0, false);
    map.add({0.5f, 0.5f, 0.5f}, 20.0f, 1.0f, 0, true);
  } catch (const std::runtime_error&) {
    // The expected outcome for almost every input.
  }
}

std::vector<std::uint8_t> with_fixed_crcs(std::span<const std::uint8_t> in) {
  std::vector<std::uint8_t> b(in.begin(), in.end());
  if (b.size() < 16) return b;
  thermolio::util::store_u32_le(b.data() + 12, thermolio::util::crc32_update(0, std::span(b.data(), 12)));
  std::size_t pos = 16;
  while (b.size() - pos >= 12) {
    const std::uint64_t length = thermolio::util::load_u64_le(b.data() + pos + 4);
    if (length > b.size() - pos - 12 || b.size() - pos - 12 - length < 4) break;
    const std::size_t end = pos + 12 + static_cast<std::size_t>(length);
    thermolio::util::store_u32_le(b.data() + end,
                                  thermolio::util::crc32_update(0, std::span(b.data() + pos, end - pos)));
    pos = end + 4;
  }
  return b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);
  load_and_check(input);
  load_and_check(with_fixed_crcs(input));
  return 0;
}
