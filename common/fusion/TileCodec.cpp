#include "common/fusion/TileCodec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/codec/ThermalCloudCodec.hpp"

namespace thermolio::fusion {
namespace {

// Voxels below this edge are the stationary-fine ones and need the finer position precision.
constexpr float kFineVoxelBelowM = 0.01f;
// float32 holds whole numbers exactly up to 2^24; a larger count is sent as that (a voxel seen 16 M times).
constexpr float kMaxExactCount = 16777216.0f;
// |offset| beyond this would overflow int64 nanoseconds (2^63 ns = 292 years).
constexpr double kMaxTimeOffsetS = 9.0e9;

[[noreturn]] void fail(const std::string& what) {
  throw codec::CodecError(codec::CodecErrorKind::kInvalidPayload, "map tile: " + what);
}

int64_t stamp_plus(int64_t stamp_ns, float offset_s, std::size_t voxel, const char* field) {
  const double s = offset_s;
  if (!(std::fabs(s) < kMaxTimeOffsetS))
    fail(std::string(field) + " of voxel " + std::to_string(voxel) + " out of range");
  const int64_t delta = std::llround(s * 1e9);
  int64_t out = 0;
  if (__builtin_add_overflow(stamp_ns, delta, &out)) {
    fail(std::string(field) + " of voxel " + std::to_string(voxel) + " overflows the tile stamp");
  }
  return out;
}

}  // namespace

std::vector<uint8_t> encode_tile(std::span<const VoxelRecord> voxels, int64_t tile_stamp_ns,
                                 const TileCodecConfig& config, codec::EncodeReport* report) {
  codec::ThermalCloud c;
  const std::size_t n = voxels.size();
  c.position_m.resize(n);
  c.temperature_c.resize(n);
  c.voxel_size_m.resize(n);
  if (config.include_statistics) {
    for (std::vector<float>* column :
         {&c.temperature_std_c, &c.temperature_min_c, &c.temperature_max_c, &c.observations}) {
      column->resize(n);
    }
  }
  if (config.include_times) {
    c.first_time_s.resize(n);
    c.last_time_s.resize(n);
  }
  bool fine = false;
  for (std::size_t i = 0; i < n; ++i) {
    const VoxelRecord& v = voxels[i];
    c.position_m[i] = {v.position_m.x(), v.position_m.y(), v.position_m.z()};
    c.temperature_c[i] = v.temperature_c;
    if (config.include_statistics) {
      c.temperature_std_c[i] = v.temperature_std_c;
      c.temperature_min_c[i] = v.temperature_min_c;
      c.temperature_max_c[i] = v.temperature_max_c;
      c.observations[i] = std::min(static_cast<float>(v.observations), kMaxExactCount);
    }
    if (config.include_times) {
      // Differences first in int64 (exact), then to seconds.
      c.first_time_s[i] = static_cast<float>(static_cast<double>(v.first_ns - tile_stamp_ns) * 1e-9);
      c.last_time_s[i] = static_cast<float>(static_cast<double>(v.last_ns - tile_stamp_ns) * 1e-9);
    }
    c.voxel_size_m[i] = v.voxel_size_m;
    fine = fine || v.voxel_size_m < kFineVoxelBelowM;
  }
  codec::EncodeOptions o;
  o.position_precision_m = fine ? config.fine_position_precision_m : config.position_precision_m;
  o.temperature_precision_c = config.temperature_precision_c;
  o.temperature_statistics_precision_c = config.temperature_precision_c;
  o.voxel_time_precision_s = config.time_precision_s;
  o.keep_order = false;  // a tile has no useful order; the kd-tree is the smaller choice
  o.speed = config.draco_speed;
  codec::EncodedCloud e = codec::encode(c, o);
  if (report != nullptr) *report = e.report;
  return std::move(e.bytes);
}

std::vector<VoxelRecord> decode_tile(std::span<const uint8_t> bytes, int64_t tile_stamp_ns,
                                     const codec::DecodeOptions& options) {
  const codec::ThermalCloud c = codec::decode(bytes, options);
  const std::size_t n = c.size();
  if (n > 0 && !c.has_temperature()) fail("no temperature attribute");
  std::vector<VoxelRecord> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    VoxelRecord& v = out[i];
    v.position_m = {c.position_m[i][0], c.position_m[i][1], c.position_m[i][2]};
    v.temperature_c = c.temperature_c[i];
    v.temperature_std_c = c.temperature_std_c.empty() ? 0.0f : std::max(0.0f, c.temperature_std_c[i]);
    v.temperature_min_c = c.temperature_min_c.empty() ? v.temperature_c : c.temperature_min_c[i];
    v.temperature_max_c = c.temperature_max_c.empty() ? v.temperature_c : c.temperature_max_c[i];
    if (!c.observations.empty()) {
      const float count = std::nearbyint(c.observations[i]);
      if (!(count >= 0.0f && count <= 4294967040.0f)) {
        fail("observation count of voxel " + std::to_string(i) + " is " + std::to_string(c.observations[i]));
      }
      v.observations = static_cast<uint32_t>(count);
    }
    v.first_ns = c.first_time_s.empty() ? tile_stamp_ns
                                        : stamp_plus(tile_stamp_ns, c.first_time_s[i], i, "first_time_s");
    v.last_ns =
        c.last_time_s.empty() ? tile_stamp_ns : stamp_plus(tile_stamp_ns, c.last_time_s[i], i, "last_time_s");
    if (!c.voxel_size_m.empty()) {
      v.voxel_size_m = c.voxel_size_m[i];
      if (!(v.voxel_size_m > 0.0f)) fail("voxel size of voxel " + std::to_string(i) + " is not > 0");
    }
  }
  return out;
}

}  // namespace thermolio::fusion
