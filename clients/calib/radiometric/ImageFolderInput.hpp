#pragma once
// `--images DIR --references refs.csv`: blackbody frames as 16-bit PNG/TIFF files and a CSV naming each
// file's reference temperature, header `file,temperature_c` and optionally a third column `time_s` (seconds,
// increasing; without it the frames are frame_interval_s apart in file order). Consecutive rows with the same
// temperature are one set point; files are relative to DIR. Frames are read one set point at a time.
#include <string>
#include <vector>

#include "common/calib/radiometric/BlackbodyMeasurement.hpp"

namespace thermolio::calib_cli {

struct ImageFolderEntry {
  std::string file;
  double temperature_c = 0;
  double time_s = 0;
};

struct ImageSetPoint {
  double reference_temperature_c = 0;
  std::vector<ImageFolderEntry> entries;
};

// Throws std::invalid_argument naming the CSV and the line for a missing header, a bad number, an empty
// file name, times that do not increase, or no rows.
std::vector<ImageSetPoint> read_references(const std::string& csv_path, double frame_interval_s);

// The set point's frames. Throws std::invalid_argument naming the file when it cannot be read or is not a
// single-channel 16-bit image.
calib::SetPointCapture load_set_point(const std::string& folder, const ImageSetPoint& set_point, bool validation);

}  // namespace thermolio::calib_cli
