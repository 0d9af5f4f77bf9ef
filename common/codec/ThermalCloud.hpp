#pragma once
// A thermal point cloud as the codec sees it: columns of float32, one entry per point. Columns rather than
// a point struct because attributes come and go independently (a scan has no temperature until the thermal
// frame has been projected onto it; a map tile may drop per-point time), and because the codec hands each
// column to Draco as one attribute.
//
// An optional attribute is absent when its column is empty; when present it has exactly one value per point.
#include <array>
#include <cstddef>
#include <vector>

namespace thermolio::codec {

struct ThermalCloud {
  // Sensor or map frame, metres; interleaved x, y, z (Draco's position layout, so encoding copies it whole).
  std::vector<std::array<float, 3>> position_m;
  // Surface temperature from the radiometric model, degrees Celsius. Empty: no thermal frame projected yet.
  std::vector<float> temperature_c;
  // LiDAR reflectivity as the sensor reports it (Livox: 0-255), no unit. Empty: not recorded.
  std::vector<float> intensity;
  // Acquisition time of each point relative to the cloud's stamp (which travels with the message, not here),
  // seconds. Empty: not recorded.
  std::vector<float> time_s;

  // Statistics of a thermal voxel (a map tile's points are voxels: fusion/TileCodec.hpp). Each is optional
  // like the columns above.
  std::vector<float> temperature_std_c;  // weighted standard deviation of the voxel's observations, degC
  std::vector<float> temperature_min_c;  // coldest and warmest observation, degC
  std::vector<float> temperature_max_c;
  std::vector<float> observations;       // observation count, a whole number (exact in float32 to 2^24)
  std::vector<float> first_time_s;       // first and last observation relative to the cloud's stamp, s
  std::vector<float> last_time_s;
  std::vector<float> voxel_size_m;       // the voxel's edge, m

  std::size_t size() const noexcept { return position_m.size(); }
  bool empty() const noexcept { return position_m.empty(); }
  bool has_temperature() const noexcept { return !temperature_c.empty(); }
  bool has_intensity() const noexcept { return !intensity.empty(); }
  bool has_time() const noexcept { return !time_s.empty(); }
  bool has_voxel_statistics() const noexcept {
    return !temperature_std_c.empty() || !temperature_min_c.empty() || !temperature_max_c.empty() ||
           !observations.empty() || !first_time_s.empty() || !last_time_s.empty() || !voxel_size_m.empty();
  }
};

}  // namespace thermolio::codec
