#include "clients/calib/radiometric/ImageFolderInput.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "common/util/TextCells.hpp"

namespace thermolio::calib_cli {

std::vector<ImageSetPoint> read_references(const std::string& csv_path, double frame_interval_s) {
  std::ifstream in(csv_path);
  if (!in) throw std::invalid_argument(csv_path + ": cannot open the references CSV");
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(csv_path + ": empty (expected a header file,temperature_c)");
  const auto header = util::split_csv_line(line);
  if (header.size() < 2 || header[0] != "file" || header[1] != "temperature_c" ||
      (header.size() == 3 && header[2] != "time_s") || header.size() > 3) {
    throw std::invalid_argument(csv_path + ": line 1: the header must be file,temperature_c[,time_s], got '" + line + "'");
  }
  const bool timed = header.size() == 3;
  std::vector<ImageSetPoint> out;
  double last_time = -INFINITY;
  int number = 1;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++number;
    if (util::trim(line).empty()) continue;
    const std::string where = csv_path + ": line " + std::to_string(number);
    const auto cells = util::split_csv_line(line);
    if (cells.size() != header.size()) throw std::invalid_argument(where + ": expected " + std::to_string(header.size()) + " columns");
    if (cells[0].empty()) throw std::invalid_argument(where + ": empty file name");
    ImageFolderEntry e;
    e.file = cells[0];
    e.temperature_c = util::parse_finite_double(cells[1], where);
    if (e.temperature_c <= -273.15) throw std::invalid_argument(where + ": temperature below absolute zero");
    e.time_s = timed ? util::parse_finite_double(cells[2], where) : static_cast<double>(rows) * frame_interval_s;
    if (!(e.time_s > last_time)) throw std::invalid_argument(where + ": time_s does not increase");
    last_time = e.time_s;
    if (out.empty() || std::abs(out.back().reference_temperature_c - e.temperature_c) > 1e-9)
      out.push_back({e.temperature_c, {}});
    out.back().entries.push_back(std::move(e));
    ++rows;
  }
  if (out.empty()) throw std::invalid_argument(csv_path + ": no frames listed");
  return out;
}

calib::SetPointCapture load_set_point(const std::string& folder, const ImageSetPoint& set_point, bool validation) {
  calib::SetPointCapture capture;
  capture.reference_temperature_c = set_point.reference_temperature_c;
  capture.validation = validation;
  for (const ImageFolderEntry& e : set_point.entries) {
    const std::string path = (std::filesystem::path(folder) / e.file).string();
    cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (image.empty()) throw std::invalid_argument(path + ": cannot read the image");
    if (image.type() != CV_16UC1) {
      throw std::invalid_argument(path + ": not a single-channel 16-bit image (raw DN frames are needed, got " +
                                  std::to_string(image.channels()) + " channels of " +
                                  std::to_string(8 * image.elemSize1()) + " bits)");
    }
    capture.frames.push_back(cv::Mat1w(image));
    capture.times_s.push_back(e.time_s);
  }
  return capture;
}

}  // namespace thermolio::calib_cli
