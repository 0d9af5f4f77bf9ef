#pragma once
// Pieces the writers share: colours from the options, the data's temperature extent, time conversion and
// writing a file atomically (a failed export never leaves a half-written file under the final name).
#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/ExportOptions.hpp"

namespace thermolio::mapio {

// The colours to write (empty when options.colormap is unset) and the range they span.
struct ResolvedColours {
  std::vector<std::array<uint8_t, 3>> rgb;
  TemperatureRange range;
};
// Throws std::invalid_argument naming `path` for a bad options.range.
ResolvedColours resolve_colours(std::span<const fusion::VoxelRecord> voxels, const ExportOptions& options,
                                const std::string& path);

// Minimum and maximum of the finite temperature_c values; nullopt when there is none.
std::optional<TemperatureRange> temperature_extent(std::span<const fusion::VoxelRecord> voxels);

// Host-clock nanoseconds (UTC) to seconds as a double (sub-microsecond resolution near today's epoch).
inline double seconds_from_ns(int64_t ns) { return static_cast<double>(ns) * 1e-9; }
// "1765683163.123456789": exact decimal seconds of a nanosecond stamp.
std::string exact_seconds_text(int64_t ns);

// Writes through `write` into PATH.tmp, then renames it to PATH. Throws std::runtime_error naming PATH when
// the file cannot be opened, written or renamed (the temporary file is removed).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace thermolio::mapio
