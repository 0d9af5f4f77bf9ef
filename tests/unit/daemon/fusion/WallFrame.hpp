#pragma once
// The fusion stage's tests feed it frames as a driver delivers them: the wall scene's image from a body pose,
// as a mapped Mono16 drivers::ThermalFrame of the rig's image size.
#include <Eigen/Geometry>
#include <cstdint>

#include "daemon/drivers/SensorDriver.hpp"
#include "tests/unit/support/WallScene.hpp"

namespace thermolio::test {

inline drivers::ThermalFrame wall_frame(const WallScene& scene, int64_t t_ns, uint64_t number,
                                        const Eigen::Isometry3d& T_world_body) {
  drivers::ThermalFrame f;
  f.host_stamp_ns = f.host_receive_ns = t_ns;
  f.host_stamp_mapped = true;
  f.frame_number = number;
  f.width = uint32_t(scene.rig.camera.intrinsics.width_px);
  f.height = uint32_t(scene.rig.camera.intrinsics.height_px);
  f.pixel_format = "Mono16";
  f.pixels = scene.render_dn(T_world_body);
  return f;
}

}  // namespace thermolio::test
