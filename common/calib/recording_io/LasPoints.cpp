#include "common/calib/recording_io/LasPoints.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace thermolio::calib {
namespace {

static_assert(std::endian::native == std::endian::little, "the LAS reader copies little-endian values as they are");

template <typename T>
T field(const char* header, std::size_t offset) {
  T value;
  std::memcpy(&value, header + offset, sizeof value);
  return value;
}

}  // namespace

std::vector<Eigen::Vector3d> read_las_points(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the LAS file");
  // The public header's fields up to the 1.4 point count (LAS 1.4 R15, Table 3; 1.0-1.3 share the layout
  // up to byte 227).
  char header[375] = {};
  in.read(header, sizeof header);
  const std::streamsize got = in.gcount();
  if (got < 227 || std::memcmp(header, "LASF", 4) != 0) throw std::runtime_error(path + ": not a LAS file (no LASF header)");
  const int major = static_cast<std::uint8_t>(header[24]), minor = static_cast<std::uint8_t>(header[25]);
  const auto point_offset = field<std::uint32_t>(header, 96);
  const auto format = field<std::uint8_t>(header, 104);
  const auto record_length = field<std::uint16_t>(header, 105);
  std::uint64_t count = field<std::uint32_t>(header, 107);
  if (major == 1 && minor >= 4 && got >= 255 && count == 0) count = field<std::uint64_t>(header, 247);
  if (format & 0xC0) throw std::runtime_error(path + ": a compressed LAZ file (decompress it to LAS first, e.g. laszip)");
  if ((format & 0x3F) > 10 || record_length < 12) {
    throw std::runtime_error(path + ": LAS point format " + std::to_string(format) + " with " +
                             std::to_string(record_length) + "-byte records is not one of formats 0-10");
  }
  const Eigen::Vector3d scale(field<double>(header, 131), field<double>(header, 139), field<double>(header, 147));
  const Eigen::Vector3d offset(field<double>(header, 155), field<double>(header, 163), field<double>(header, 171));
  if (!scale.allFinite() || !offset.allFinite() || scale.minCoeff() <= 0) {
    throw std::runtime_error(path + ": the LAS header's scale or offset is not finite and positive");
  }
  in.clear();
  in.seekg(point_offset);
  std::vector<Eigen::Vector3d> points;
  points.reserve(count);
  std::vector<char> chunk(std::size_t(record_length) * 65536);
  std::uint64_t read = 0;
  while (read < count) {
    const std::uint64_t n = std::min<std::uint64_t>(count - read, 65536);
    in.read(chunk.data(), std::streamsize(n * record_length));
    if (std::uint64_t(in.gcount()) != n * record_length) {
      throw std::runtime_error(path + ": ends after " + std::to_string(read + std::uint64_t(in.gcount()) / record_length) +
                               " of its " + std::to_string(count) + " points");
    }
    for (std::uint64_t i = 0; i < n; ++i) {
      const char* r = chunk.data() + i * record_length;
      const Eigen::Vector3d xyz(field<std::int32_t>(r, 0), field<std::int32_t>(r, 4), field<std::int32_t>(r, 8));
      points.push_back(xyz.cwiseProduct(scale) + offset);
    }
    read += n;
  }
  return points;
}

}  // namespace thermolio::calib
