#pragma once
// A non-owning view of one raw thermal frame (row-major DN), as the camera driver delivers it.
#include <cstdint>

namespace thermolio::fusion {

struct ThermalImageView {
  int width_px = 0;
  int height_px = 0;
  const uint16_t* dn = nullptr;  // width_px * height_px values
  int64_t stamp_ns = 0;          // exposure, host clock
};

}  // namespace thermolio::fusion
