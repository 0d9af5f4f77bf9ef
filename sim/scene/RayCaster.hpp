#pragma once
// Ray casting against a Scene with Embree 3: nearest hits for LiDAR beams and camera pixels, occlusion for
// sun shadows and line-of-sight checks, and the closest surface point to any world point (for ground-truth
// temperature queries). Built once per scene; every query is const and thread-safe (each call keeps its
// own Embree context on the stack), so one RayCaster serves the LiDAR and the camera threads together.
//
//   RayCaster caster(scene);
//   std::vector<Eigen::Vector3f> dirs = ...;                 // unit directions, world frame
//   std::vector<RayHit> hits(dirs.size());
//   caster.intersect(origin, dirs, hits, 200.0f);            // one origin (a sensor), many rays
//   for (const RayHit& h : hits) if (h.hit()) use(h.distance_m, h.surface_id, h.normal, h.point);
//
// Batches go to Embree as 16-ray packets (RayQueryMode::kPacket16). tests/bench/sim_raycast, overpass scene,
// one thread (CPU time): thermal 640x512 frame 57-61 M rays/s in packets, 56-57 M with rtcIntersect1M,
// 12-13 M with a loop of rtcIntersect1; Avia LiDAR rays 47-51 M / 40-41 M / 15 M. 4x4 pixel tiles instead of
// 16 x 1 row strips made no difference beyond the run-to-run noise (+-10 %), so pass rays in natural order.
// The one-origin batch (camera pixels) writes the lanes that stay the same (origin, tnear, mask ...) once
// per batch, not per packet, and takes the hit's point from the caller's floats: bench_sim_realtime, overpass
// walk, the frame's primary cast 5.4 -> 4.0 ms, the same hits bit for bit.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>

#include "sim/scene/Scene.hpp"

namespace thermolio::sim {

struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();  // unit length
};

inline constexpr std::int32_t kNoSurface = -1;

struct RayHit {
  float distance_m = std::numeric_limits<float>::infinity();  // along the unit direction; inf: no hit
  std::int32_t surface_id = kNoSurface;                       // index into Scene surfaces
  std::uint32_t triangle_id = 0;                              // within that surface's mesh
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();           // unit outward normal of the triangle hit
  Eigen::Vector3f point = Eigen::Vector3f::Zero();            // origin + distance * direction
  bool hit() const { return surface_id != kNoSurface; }
};

struct ClosestSurfacePoint {
  std::int32_t surface_id = kNoSurface;
  std::uint32_t triangle_id = 0;
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  float distance_m = 0.0f;
};

enum class RayQueryMode {
  kSingle,    // a loop of rtcIntersect1
  kPacket16,  // rtcIntersect16 on 16 consecutive rays (default)
  kStream,    // rtcIntersect1M on the whole batch (Embree's own stream splitting)
};

struct RayCasterConfig {
  RayQueryMode query_mode = RayQueryMode::kPacket16;
  // Tell Embree the rays of a batch are coherent (neighbouring pixels / beams): faster for sensors.
  bool coherent_rays = true;
  // Threads Embree may use to build the BVH (scenes here have few triangles; 1 keeps it off the sensor cores).
  int build_threads = 1;
  // Rays start this far along their direction, so a ray from a surface does not hit that surface again.
  float ray_start_offset_m = 1.0e-4f;
};

class RayCaster {
 public:
  // Throws std::runtime_error with Embree's message when the device or the BVH cannot be created.
  explicit RayCaster(const Scene& scene, const RayCasterConfig& config = {});
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  const Scene& scene() const { return scene_; }
  const RayCasterConfig& config() const { return config_; }

  // Nearest hit within max_distance_m for each ray; hits.size() must equal rays.size() (else
  // std::invalid_argument).
  void intersect(std::span<const Ray> rays, std::span<RayHit> hits,
                 float max_distance_m = std::numeric_limits<float>::infinity()) const;
  // Many rays from one origin (a sensor).
  void intersect(const Eigen::Vector3f& origin, std::span<const Eigen::Vector3f> directions,
                 std::span<RayHit> hits, float max_distance_m = std::numeric_limits<float>::infinity()) const;
  // ... given in the sensor's frame: ray i runs along R_world_sensor * directions_sensor[i], which is
  // stored in directions_world[i] (for the caller's later use) as the packets are filled: one pass over the
  // rays instead of a rotation pass and a cast pass. The same floats and hits, bit for bit, as rotating
  // first and calling the form above. All spans of one size.
  void intersect(const Eigen::Vector3f& origin, const Eigen::Matrix3f& R_world_sensor,
                 std::span<const Eigen::Vector3f> directions_sensor,
                 std::span<Eigen::Vector3f> directions_world, std::span<RayHit> hits,
                 float max_distance_m = std::numeric_limits<float>::infinity()) const;
  RayHit intersect(const Ray& ray, float max_distance_m = std::numeric_limits<float>::infinity()) const;

  // True when something lies on the ray within max_distance_m. Shadow queries only see surfaces with
  // casts_shadow (shadow_casters_only) - e.g. a glass pane may be set not to cast one.
  bool occluded(const Ray& ray, float max_distance_m = std::numeric_limits<float>::infinity(),
                bool shadow_casters_only = false) const;
  // Batch form: blocked[i] = 1 when ray i is occluded.
  void occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked,
                float max_distance_m = std::numeric_limits<float>::infinity(),
                bool shadow_casters_only = false) const;

  // The surface point nearest to `point` within max_distance_m (Embree rtcPointQuery), if any.
  std::optional<ClosestSurfacePoint> closest_point(const Eigen::Vector3f& point, float max_distance_m) const;

 private:
  struct Embree;
  const Scene& scene_;
  RayCasterConfig config_;
  std::unique_ptr<Embree> embree_;
};

}  // namespace thermolio::sim
