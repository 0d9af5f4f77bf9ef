#pragma once
// LAS 1.4 (ASPRS, R15) of thermal voxels, written by hand (no LAS library is packaged on Debian).
//
// Layout: 375-byte public header; VLR 1 "LASF_Projection"/2112 with an OGC WKT LOCAL_CS for the LIO world
// frame (PDRF 6+ must use WKT; the map is not geo-referenced); VLR 2 "LASF_Spec"/4 (Extra Bytes) describing
// the per-point extra bytes; point data records of format 6, or 7 when options.colormap adds RGB; no EVLRs.
//
// Per point: X Y Z scaled integers (see las_scale_m), intensity 0 (a LiDAR return strength we do not carry;
// temperature is NOT folded into it), return 1 of 1, classification 0 (never classified), point source id =
// session index (0 when it exceeds 65535), GPS time = the voxel's LAST observation in Adjusted Standard GPS
// time (global encoding bit 0 set: GPS seconds since 1980-01-06 minus 1e9, leap seconds applied from the UTC
// host clock), RGB (format 7) = 8-bit colour x 257 (full 16-bit scale).
// Extra bytes, in order (name: type, unit):
//   temperature_c float °C, temperature_std_c float °C, temperature_min_c float °C, temperature_max_c float
//   °C, observations uint32, first_gps_time double (first observation, same time base as GPS time), session
//   uint32, voxel_size_m float m.
// Written atomically; a non-finite position or one too far to encode throws std::invalid_argument naming
// the path, an I/O failure std::runtime_error.
#include <cstdint>
#include <span>
#include <string>

#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/ExportOptions.hpp"

namespace thermolio::mapio {

void write_las(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
               const ExportOptions& options = {});

// UTC nanoseconds since 1970 -> Adjusted Standard GPS time (s): GPS time minus 1e9, GPS time counting from
// 1980-01-06 00:00:00 UTC and running ahead of UTC by the leap seconds since then (18 s since 2017-01-01).
double adjusted_standard_gps_time_s(int64_t utc_ns);

// The coordinate scale used for a cloud whose points lie within half_extent_m of the offset: 0.1 mm while
// int32 can hold it (±214 km), else 1 mm (±2147 km); beyond that 0 (cannot be encoded).
double las_scale_m(double half_extent_m);

}  // namespace thermolio::mapio
