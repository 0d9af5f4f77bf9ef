#pragma once
// What an encode() call did: the quantisation it chose per attribute, the error bound that guarantees,
// and the sizes. The bound is derived from the bits and the attribute's range (Quantisation.hpp), not
// measured, so it can be trusted without decoding.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/codec/CloudContainer.hpp"

namespace thermolio::codec {

struct AttributeReport {
  bool present = false;
  int quantisation_bits = 0;
  double requested_precision = 0.0;  // from EncodeOptions, in the attribute's unit
  double max_error_bound = 0.0;      // largest |decoded - input| of any value (per axis for positions)
  double extent = 0.0;               // range Draco quantises over (largest max - min over the components)
  bool precision_met = true;         // max_error_bound <= requested_precision
};

struct EncodeReport {
  std::uint32_t point_count = 0;
  DracoMethod method = DracoMethod::kKdTree;
  AttributeReport position_m;
  AttributeReport temperature_c;
  AttributeReport intensity;
  AttributeReport time_s;
  AttributeReport temperature_std_c;
  AttributeReport temperature_min_c;
  AttributeReport temperature_max_c;
  AttributeReport observations;
  AttributeReport first_time_s;
  AttributeReport last_time_s;
  AttributeReport voxel_size_m;
  std::size_t raw_float32_bytes = 0;  // the same columns as float32: 12 B/point + 4 per optional attribute
  std::size_t encoded_bytes = 0;      // container header + Draco stream

  double compression_ratio() const {
    return encoded_bytes == 0 ? 0.0
                              : static_cast<double>(raw_float32_bytes) / static_cast<double>(encoded_bytes);
  }
  double bytes_per_point() const {
    return point_count == 0 ? 0.0 : static_cast<double>(encoded_bytes) / point_count;
  }
  bool all_precisions_met() const {
    return position_m.precision_met && temperature_c.precision_met && intensity.precision_met &&
           time_s.precision_met && temperature_std_c.precision_met && temperature_min_c.precision_met &&
           temperature_max_c.precision_met && observations.precision_met && first_time_s.precision_met &&
           last_time_s.precision_met && voxel_size_m.precision_met;
  }
};

struct EncodedCloud {
  std::vector<std::uint8_t> bytes;
  EncodeReport report;
};

}  // namespace thermolio::codec
