#include "common/mapio/CsvWriter.hpp"

#include <charconv>
#include <ostream>

#include "common/mapio/ExportCommon.hpp"

namespace thermolio::mapio {
namespace {

void append(std::string& line, float value) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, value);
  line.append(text, r.ptr);
}
void append(std::string& line, uint32_t value) {
  char text[16];
  const auto r = std::to_chars(text, text + sizeof text, value);
  line.append(text, r.ptr);
}

}  // namespace

void write_csv(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
               const ExportOptions& options) {
  const ResolvedColours colours = resolve_colours(voxels, options, path);
  const bool with_rgb = !colours.rgb.empty();
  write_file_atomically(path, [&](std::ostream& out) {
    out << "x_m,y_m,z_m,temperature_c,temperature_std_c,temperature_min_c,temperature_max_c,observations,"
           "first_time_s,last_time_s,session,voxel_size_m"
        << (with_rgb ? ",red,green,blue" : "") << "\n";
    std::string line;
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      const auto& v = voxels[i];
      line.clear();
      for (float f : {v.position_m.x(), v.position_m.y(), v.position_m.z(), v.temperature_c,
                      v.temperature_std_c, v.temperature_min_c, v.temperature_max_c}) {
        append(line, f);
        line += ',';
      }
      append(line, v.observations);
      line += ',';
      line += exact_seconds_text(v.first_ns);
      line += ',';
      line += exact_seconds_text(v.last_ns);
      line += ',';
      append(line, v.session_index);
      line += ',';
      append(line, v.voxel_size_m);
      if (with_rgb) {
        for (uint8_t c : colours.rgb[i]) {
          line += ',';
          append(line, uint32_t{c});
        }
      }
      line += '\n';
      out << line;
    }
  });
}

}  // namespace thermolio::mapio
