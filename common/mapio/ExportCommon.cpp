#include "common/mapio/ExportCommon.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace thermolio::mapio {

ResolvedColours resolve_colours(std::span<const fusion::VoxelRecord> voxels, const ExportOptions& options,
                                const std::string& path) {
  ResolvedColours out;
  if (options.range) {
    const auto& r = *options.range;
    if (!std::isfinite(r.min_c) || !std::isfinite(r.max_c) || r.min_c > r.max_c) {
      throw std::invalid_argument(path + ": colour range " + std::to_string(r.min_c) + " .. " +
                                  std::to_string(r.max_c) + " °C is not a finite range with min <= max");
    }
    out.range = r;
  } else {
    out.range = robust_range(voxels);
  }
  if (!options.colormap) return out;
  out.rgb.reserve(voxels.size());
  for (const auto& v : voxels)
    out.rgb.push_back(colour(*options.colormap, range_fraction(out.range, v.temperature_c)));
  return out;
}

std::optional<TemperatureRange> temperature_extent(std::span<const fusion::VoxelRecord> voxels) {
  std::optional<TemperatureRange> extent;
  for (const auto& v : voxels) {
    if (!std::isfinite(v.temperature_c)) continue;
    if (!extent) {
      extent = TemperatureRange{v.temperature_c, v.temperature_c};
    } else {
      extent->min_c = std::min<double>(extent->min_c, v.temperature_c);
      extent->max_c = std::max<double>(extent->max_c, v.temperature_c);
    }
  }
  return extent;
}

std::string exact_seconds_text(int64_t ns) {
  // Split on the magnitude so INT64_MIN and negative stamps print correctly.
  const bool negative = ns < 0;
  const uint64_t magnitude = negative ? uint64_t{0} - static_cast<uint64_t>(ns) : static_cast<uint64_t>(ns);
  char text[40];
  std::snprintf(text, sizeof text, "%s%llu.%09llu", negative ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1'000'000'000ULL),
                static_cast<unsigned long long>(magnitude % 1'000'000'000ULL));
  return text;
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot create " + tmp + ": " + std::strerror(errno));
    try {
      write(out);
      out.flush();
    } catch (...) {
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp + " into place: " + reason);
  }
}

}  // namespace thermolio::mapio
