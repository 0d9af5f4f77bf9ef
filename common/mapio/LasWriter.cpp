#include "common/mapio/LasWriter.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "common/mapio/ExportCommon.hpp"
#include "common/util/Version.hpp"

namespace thermolio::mapio {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the LAS writer copies little-endian values as they are");

constexpr std::size_t kHeaderBytes = 375;
constexpr std::size_t kVlrHeaderBytes = 54;
constexpr std::size_t kExtraBytesDescriptorBytes = 192;
constexpr int64_t kGpsEpochUnixS = 315964800;  // 1980-01-06 00:00:00 UTC

// UTC instants (Unix s) from which GPS - UTC grew by one second (IERS Bulletin C; none announced after 2017).
constexpr int64_t kLeapSecondStartsUnixS[] = {
    362793600, 394329600, 425865600, 489024000, 567993600,  631152000,  662688000,  709948800,  741484800,
    773020800, 820454400, 867715200, 915148800, 1136073600, 1230768000, 1341100800, 1435708800, 1483228800,
};

constexpr const char* kWkt =
    "LOCAL_CS[\"Thermo-LIO world (gravity-aligned, z up)\",LOCAL_DATUM[\"LIO world frame\",0],"
    "UNIT[\"metre\",1],AXIS[\"X\",OTHER],AXIS[\"Y\",OTHER],AXIS[\"Z\",UP]]";

// LAS 1.4 Table 24 data types.
enum ExtraType : uint8_t { kUint32 = 5, kFloat = 9, kDouble = 10 };
struct ExtraField {
  const char* name;
  ExtraType type;
  std::size_t size;
  const char* description;  // <= 31 characters
};
constexpr ExtraField kExtraFields[] = {
    {"temperature_c", kFloat, 4, "mean surface temperature, degC"},
    {"temperature_std_c", kFloat, 4, "std of observations, degC"},
    {"temperature_min_c", kFloat, 4, "lowest observation, degC"},
    {"temperature_max_c", kFloat, 4, "highest observation, degC"},
    {"observations", kUint32, 4, "thermal observations"},
    {"first_gps_time", kDouble, 8, "first obs, adj. std GPS time s"},
    {"session", kUint32, 4, "session index in the map"},
    {"voxel_size_m", kFloat, 4, "voxel edge length, m"},
};
constexpr std::size_t extra_bytes_per_point() {
  std::size_t n = 0;
  for (const auto& f : kExtraFields) n += f.size;
  return n;
}

class Bytes {
 public:
  explicit Bytes(std::size_t size) : data_(size, 0) {}
  template <typename T>
  void put(std::size_t offset, T value) {
    std::memcpy(data_.data() + offset, &value, sizeof value);
  }
  void put_text(std::size_t offset, std::size_t field_bytes, const std::string& text) {
    std::memcpy(data_.data() + offset, text.data(), std::min(field_bytes, text.size()));  // rest stays NUL
  }
  const std::vector<uint8_t>& data() const { return data_; }

 private:
  std::vector<uint8_t> data_;
};

void write_bytes(std::ostream& out, const std::vector<uint8_t>& bytes) {
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

Bytes vlr_header(const std::string& user_id, uint16_t record_id, std::size_t length,
                 const std::string& description) {
  Bytes h(kVlrHeaderBytes);
  h.put_text(2, 16, user_id);
  h.put<uint16_t>(18, record_id);
  h.put<uint16_t>(20, static_cast<uint16_t>(length));
  h.put_text(22, 32, description);
  return h;
}

}  // namespace

double adjusted_standard_gps_time_s(int64_t utc_ns) {
  // Floor division without overflow, for stamps before 1970 too.
  int64_t unix_s = utc_ns / 1'000'000'000;
  int64_t fraction_ns = utc_ns % 1'000'000'000;
  if (fraction_ns < 0) {
    unix_s -= 1;
    fraction_ns += 1'000'000'000;
  }
  int64_t leap = 0;
  for (int64_t start : kLeapSecondStartsUnixS) leap += unix_s >= start ? 1 : 0;
  // Whole seconds and the fraction apart: the sum stays exact to well below a microsecond.
  const int64_t whole_s = unix_s - kGpsEpochUnixS + leap - 1'000'000'000;
  return static_cast<double>(whole_s) + static_cast<double>(fraction_ns) * 1e-9;
}

double las_scale_m(double half_extent_m) {
  constexpr double kMaxRecord = 2147483647.0 * 0.999;  // a margin for rounding
  if (!(half_extent_m >= 0)) return 0;
  if (half_extent_m / 0.0001 <= kMaxRecord) return 0.0001;
  if (half_extent_m / 0.001 <= kMaxRecord) return 0.001;
  return 0;
}

void write_las(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
               const ExportOptions& options) {
  const ResolvedColours colours = resolve_colours(voxels, options, path);
  const bool with_rgb = !colours.rgb.empty();

  // Scale and offset from the bounds: offset = the bounds' centre rounded to whole metres.
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const Eigen::Vector3d p = voxels[i].position_m.cast<double>();
    if (!p.allFinite()) {
      throw std::invalid_argument(path + ": voxel " + std::to_string(i) + " has a non-finite position");
    }
    lo = i == 0 ? p : lo.cwiseMin(p);
    hi = i == 0 ? p : hi.cwiseMax(p);
  }
  const Eigen::Vector3d offset =
      voxels.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(((lo + hi) / 2).array().round());
  const double half_extent =
      std::max((hi - offset).cwiseAbs().maxCoeff(), (lo - offset).cwiseAbs().maxCoeff());
  const double scale = las_scale_m(half_extent);
  if (scale == 0) {
    throw std::invalid_argument(path + ": the points span " + std::to_string(2 * half_extent) +
                                " m, too far apart for LAS int32 coordinates at 1 mm");
  }

  const uint8_t format = with_rgb ? 7 : 6;
  const std::size_t base_bytes = with_rgb ? 36 : 30;
  const std::size_t record_bytes = base_bytes + extra_bytes_per_point();
  const std::string wkt(kWkt);
  const std::size_t wkt_bytes = wkt.size() + 1;  // NUL-terminated
  const std::size_t extra_vlr_bytes = std::size(kExtraFields) * kExtraBytesDescriptorBytes;
  const std::size_t point_data_offset = kHeaderBytes + 2 * kVlrHeaderBytes + wkt_bytes + extra_vlr_bytes;

  // Quantise first: the header's bounds are those of the stored coordinates.
  std::vector<std::array<int32_t, 3>> records(voxels.size());
  Eigen::Vector3d stored_lo = Eigen::Vector3d::Zero(), stored_hi = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    Eigen::Vector3d stored;
    for (int a = 0; a < 3; ++a) {
      const double q = std::round((static_cast<double>(voxels[i].position_m[a]) - offset[a]) / scale);
      records[i][a] = static_cast<int32_t>(q);
      stored[a] = offset[a] + records[i][a] * scale;
    }
    stored_lo = i == 0 ? stored : stored_lo.cwiseMin(stored);
    stored_hi = i == 0 ? stored : stored_hi.cwiseMax(stored);
  }

  Bytes header(kHeaderBytes);
  header.put_text(0, 4, "LASF");
  header.put<uint16_t>(4, 0);                      // file source id: an aggregate of sources
  header.put<uint16_t>(6, (1u << 0) | (1u << 4));  // adjusted standard GPS time; CRS as WKT
  header.put<uint8_t>(24, 1);
  header.put<uint8_t>(25, 4);
  header.put_text(26, 32, "thermal voxel map");
  header.put_text(58, 32, "thermolio " + std::string(util::software_version()));
  {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    header.put<uint16_t>(90, static_cast<uint16_t>(utc.tm_yday + 1));
    header.put<uint16_t>(92, static_cast<uint16_t>(utc.tm_year + 1900));
  }
  header.put<uint16_t>(94, static_cast<uint16_t>(kHeaderBytes));
  header.put<uint32_t>(96, static_cast<uint32_t>(point_data_offset));
  header.put<uint32_t>(100, 2);
  header.put<uint8_t>(104, format);
  header.put<uint16_t>(105, static_cast<uint16_t>(record_bytes));
  // 107..130: legacy point counts, zero for PDRF 6 and above.
  for (int a = 0; a < 3; ++a) {
    header.put<double>(131 + 8 * a, scale);
    header.put<double>(155 + 8 * a, offset[a]);
    header.put<double>(179 + 16 * a, stored_hi[a]);  // max x, min x, max y, min y, max z, min z
    header.put<double>(187 + 16 * a, stored_lo[a]);
  }
  // 227 waveform start, 235 first EVLR, 243 EVLR count: all zero.
  header.put<uint64_t>(247, voxels.size());
  header.put<uint64_t>(255, voxels.size());  // every point is return 1 of 1

  Bytes wkt_vlr(wkt_bytes);
  wkt_vlr.put_text(0, wkt.size(), wkt);
  Bytes extra_vlr(extra_vlr_bytes);
  for (std::size_t k = 0; k < std::size(kExtraFields); ++k) {
    const std::size_t at = k * kExtraBytesDescriptorBytes;
    extra_vlr.put<uint8_t>(at + 2, kExtraFields[k].type);
    extra_vlr.put<uint8_t>(at + 3, 0);  // options: no no_data, min, max, scale or offset
    extra_vlr.put_text(at + 4, 32, kExtraFields[k].name);
    extra_vlr.put_text(at + 160, 32, kExtraFields[k].description);
  }

  write_file_atomically(path, [&](std::ostream& out) {
    write_bytes(out, header.data());
    write_bytes(out, vlr_header("LASF_Projection", 2112, wkt_bytes, "OGC WKT: LIO world, local").data());
    write_bytes(out, wkt_vlr.data());
    write_bytes(out, vlr_header("LASF_Spec", 4, extra_vlr_bytes, "thermal voxel attributes").data());
    write_bytes(out, extra_vlr.data());

    constexpr std::size_t kBlock = 65536;
    std::vector<char> block;
    for (std::size_t start = 0; start < voxels.size(); start += kBlock) {
      const std::size_t end = std::min(voxels.size(), start + kBlock);
      block.assign((end - start) * record_bytes, 0);
      char* p = block.data();
      auto put = [&p](auto value) {
        std::memcpy(p, &value, sizeof value);
        p += sizeof value;
      };
      for (std::size_t i = start; i < end; ++i) {
        const auto& v = voxels[i];
        put(records[i][0]);
        put(records[i][1]);
        put(records[i][2]);
        put(uint16_t{0});    // intensity
        put(uint8_t{0x11});  // return number 1, number of returns 1
        put(uint8_t{0});     // classification flags, scanner channel, scan direction, edge
        put(uint8_t{0});     // classification: created, never classified
        put(uint8_t{0});     // user data
        put(int16_t{0});     // scan angle
        put(static_cast<uint16_t>(v.session_index <= 65535 ? v.session_index : 0));  // point source id
        put(adjusted_standard_gps_time_s(v.last_ns));
        if (with_rgb) {
          for (uint8_t c : colours.rgb[i]) put(static_cast<uint16_t>(c * 257));
        }
        put(v.temperature_c);
        put(v.temperature_std_c);
        put(v.temperature_min_c);
        put(v.temperature_max_c);
        put(v.observations);
        put(adjusted_standard_gps_time_s(v.first_ns));
        put(v.session_index);
        put(v.voxel_size_m);
      }
      out.write(block.data(), static_cast<std::streamsize>(block.size()));
    }
  });
}

}  // namespace thermolio::mapio
