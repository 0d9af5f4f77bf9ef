#include "sim/scene/RayCaster.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace thermolio::sim {

struct RayCaster::Embree {
  RTCDevice device = nullptr;
  RTCScene all = nullptr;      // every surface
  RTCScene casters = nullptr;  // surfaces that cast shadows (== all when every surface does)
  std::string error;

  ~Embree() {
    if (casters && casters != all) rtcReleaseScene(casters);
    if (all) rtcReleaseScene(all);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

void on_embree_error(void* user, RTCError code, const char* message) {
  *static_cast<std::string*>(user) = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : "");
}

RTCScene build_scene(RTCDevice device, const Scene& scene, bool casters_only) {
  RTCScene s = rtcNewScene(device);
  rtcSetSceneBuildQuality(s, RTC_BUILD_QUALITY_HIGH);
  for (std::size_t id = 0; id < scene.surface_count(); ++id) {
    if (casters_only && !scene.surface(id).casts_shadow) continue;
    const TriangleMesh& m = scene.mesh(id);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), m.vertices.size()));
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), m.triangles.size()));
    if (!v || !t) {
      rtcReleaseGeometry(g);
      rtcReleaseScene(s);
      return nullptr;
    }
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] = m.vertices[i][k];
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) t[3 * i + k] = m.triangles[i][k];
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(s, g, static_cast<unsigned>(id));  // geometry id == surface id
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(s);
  return s;
}

// Inlined into the packet loops (GCC kept it a call: ~3 % of a simulated second's time in the call itself).
[[gnu::always_inline]] inline void fill_hit(const Scene& scene, const Eigen::Vector3f& origin,
                                            const Eigen::Vector3f& dir, float tfar, unsigned geom,
                                            unsigned prim, RayHit& out) {
  if (geom == RTC_INVALID_GEOMETRY_ID) {
    out = RayHit{};
    return;
  }
  out.distance_m = tfar;
  out.surface_id = static_cast<std::int32_t>(geom);
  out.triangle_id = prim;
  out.normal = scene.mesh(geom).normals[prim];
  out.point = origin + tfar * dir;
}

// Gathers rays [begin, begin + n) (n <= 16) into a packet, with the lanes beyond n invalid.
template <typename RayAt>
void intersect_packets(RTCScene s, RTCIntersectContext* ctx, const Scene& scene, std::size_t count, RayAt ray_at,
                       std::span<RayHit> hits, float tnear, float tfar) {
  alignas(64) RTCRayHit16 p;
  alignas(64) int valid[16];
  for (std::size_t begin = 0; begin < count; begin += 16) {
    const std::size_t n = std::min<std::size_t>(16, count - begin);
    for (std::size_t k = 0; k < 16; ++k) {
      const bool live = k < n;
      valid[k] = live ? -1 : 0;
      const Ray r = live ? ray_at(begin + k) : Ray{};
      p.ray.org_x[k] = r.origin.x();
      p.ray.org_y[k] = r.origin.y();
      p.ray.org_z[k] = r.origin.z();
      p.ray.dir_x[k] = r.direction.x();
      p.ray.dir_y[k] = r.direction.y();
      p.ray.dir_z[k] = r.direction.z();
      p.ray.tnear[k] = tnear;
      p.ray.tfar[k] = tfar;
      p.ray.time[k] = 0.0f;
      p.ray.mask[k] = 0xFFFFFFFFu;
      p.ray.id[k] = static_cast<unsigned>(k);
      p.ray.flags[k] = 0;
      p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, s, ctx, &p);
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3f o(p.ray.org_x[k], p.ray.org_y[k], p.ray.org_z[k]);
      const Eigen::Vector3f d(p.ray.dir_x[k], p.ray.dir_y[k], p.ray.dir_z[k]);
      fill_hit(scene, o, d, p.ray.tfar[k], p.hit.geomID[k], p.hit.primID[k], hits[begin + k]);
    }
  }
}

// Many rays from one origin (a camera's pixels): the same packets as intersect_packets, but the lanes that
// do not change between packets (origin, tnear, time, mask, id, flags) are written once, and a hit's point
// is made from the caller's origin and direction, the very floats the packet held. Embree writes only tfar
// and the hit fields of a packet, so the results are those of intersect_packets bit for bit (a unit test
// compares the two). direction_at(i) gives ray i's direction (and may store it for the caller).
template <typename DirectionAt>
void intersect_packets_from(RTCScene s, RTCIntersectContext* ctx, const Scene& scene,
                            const Eigen::Vector3f& origin, std::size_t count, DirectionAt direction_at,
                            std::span<RayHit> hits, float tnear, float tfar) {
  alignas(64) RTCRayHit16 p;
  alignas(64) int valid[16];
  Eigen::Vector3f d[16];
  for (std::size_t k = 0; k < 16; ++k) {
    p.ray.org_x[k] = origin.x();
    p.ray.org_y[k] = origin.y();
    p.ray.org_z[k] = origin.z();
    p.ray.tnear[k] = tnear;
    p.ray.time[k] = 0.0f;
    p.ray.mask[k] = 0xFFFFFFFFu;
    p.ray.id[k] = static_cast<unsigned>(k);
    p.ray.flags[k] = 0;
  }
  for (std::size_t begin = 0; begin < count; begin += 16) {
    const std::size_t n = std::min<std::size_t>(16, count - begin);
    for (std::size_t k = 0; k < 16; ++k) {
      const bool live = k < n;
      valid[k] = live ? -1 : 0;
      d[k] = live ? direction_at(begin + k) : Eigen::Vector3f::UnitX();
      p.ray.dir_x[k] = d[k].x();
      p.ray.dir_y[k] = d[k].y();
      p.ray.dir_z[k] = d[k].z();
      p.ray.tfar[k] = tfar;
      p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, s, ctx, &p);
    for (std::size_t k = 0; k < n; ++k)
      fill_hit(scene, origin, d[k], p.ray.tfar[k], p.hit.geomID[k], p.hit.primID[k], hits[begin + k]);
  }
}

RTCRayHit single_rayhit(const Ray& r, float tnear, float tfar) {
  RTCRayHit rh;
  rh.ray.org_x = r.origin.x();
  rh.ray.org_y = r.origin.y();
  rh.ray.org_z = r.origin.z();
  rh.ray.dir_x = r.direction.x();
  rh.ray.dir_y = r.direction.y();
  rh.ray.dir_z = r.direction.z();
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

template <typename RayAt>
void intersect_any(RTCScene s, RayQueryMode mode, bool coherent, const Scene& scene, std::size_t count,
                   RayAt ray_at, std::span<RayHit> hits, float tnear, float tfar) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  switch (mode) {
    case RayQueryMode::kPacket16:
      intersect_packets(s, &ctx, scene, count, ray_at, hits, tnear, tfar);
      return;
    case RayQueryMode::kSingle:
      for (std::size_t i = 0; i < count; ++i) {
        const Ray r = ray_at(i);
        RTCRayHit rh = single_rayhit(r, tnear, tfar);
        rtcIntersect1(s, &ctx, &rh);
        fill_hit(scene, r.origin, r.direction, rh.ray.tfar, rh.hit.geomID, rh.hit.primID, hits[i]);
      }
      return;
    case RayQueryMode::kStream: {
      constexpr std::size_t kChunk = 256;  // bounded stack use, still long streams for Embree
      RTCRayHit chunk[kChunk];
      for (std::size_t begin = 0; begin < count; begin += kChunk) {
        const std::size_t n = std::min(kChunk, count - begin);
        for (std::size_t k = 0; k < n; ++k) chunk[k] = single_rayhit(ray_at(begin + k), tnear, tfar);
        rtcIntersect1M(s, &ctx, chunk, static_cast<unsigned>(n), sizeof(RTCRayHit));
        for (std::size_t k = 0; k < n; ++k) {
          const Ray r = ray_at(begin + k);
          fill_hit(scene, r.origin, r.direction, chunk[k].ray.tfar, chunk[k].hit.geomID, chunk[k].hit.primID,
                   hits[begin + k]);
        }
      }
      return;
    }
  }
}

struct PointQueryState {
  const Scene* scene;
  ClosestSurfacePoint best;
  bool found = false;
};

bool point_query_callback(RTCPointQueryFunctionArguments* args) {
  auto* st = static_cast<PointQueryState*>(args->userPtr);
  const TriangleMesh& m = st->scene->mesh(args->geomID);
  const auto& tri = m.triangles[args->primID];
  const Eigen::Vector3f q(args->query->x, args->query->y, args->query->z);
  const Eigen::Vector3f c = closest_point_on_triangle(q, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]);
  const float d = (c - q).norm();
  if (d <= args->query->radius) {
    args->query->radius = d;  // shrink the search to what beats this one
    st->best = {static_cast<std::int32_t>(args->geomID), args->primID, c, m.normals[args->primID], d};
    st->found = true;
    return true;
  }
  return false;
}

}  // namespace

RayCaster::RayCaster(const Scene& scene, const RayCasterConfig& config)
    : scene_(scene), config_(config), embree_(std::make_unique<Embree>()) {
  const std::string device_config = "threads=" + std::to_string(std::max(1, config.build_threads));
  embree_->device = rtcNewDevice(device_config.c_str());
  if (!embree_->device)
    throw std::runtime_error("RayCaster: cannot create an Embree device (error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(embree_->device, on_embree_error, &embree_->error);
  embree_->all = build_scene(embree_->device, scene, false);
  const bool every_surface_casts = std::all_of(scene.description().surfaces.begin(),
                                               scene.description().surfaces.end(),
                                               [](const SurfaceSpec& s) { return s.casts_shadow; });
  embree_->casters = every_surface_casts ? embree_->all : build_scene(embree_->device, scene, true);
  if (!embree_->all || !embree_->casters || !embree_->error.empty())
    throw std::runtime_error("RayCaster: building the BVH of scene '" + scene.name() + "' failed: " +
                             embree_->error);
}

RayCaster::~RayCaster() = default;

void RayCaster::intersect(std::span<const Ray> rays, std::span<RayHit> hits, float max_distance_m) const {
  if (rays.size() != hits.size()) throw std::invalid_argument("RayCaster::intersect: rays and hits differ in size");
  intersect_any(embree_->all, config_.query_mode, config_.coherent_rays, scene_, rays.size(),
                [&](std::size_t i) { return rays[i]; }, hits, config_.ray_start_offset_m, max_distance_m);
}

void RayCaster::intersect(const Eigen::Vector3f& origin, std::span<const Eigen::Vector3f> directions,
                          std::span<RayHit> hits, float max_distance_m) const {
  if (directions.size() != hits.size())
    throw std::invalid_argument("RayCaster::intersect: directions and hits differ in size");
  if (config_.query_mode == RayQueryMode::kPacket16) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (config_.coherent_rays) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    intersect_packets_from(
        embree_->all, &ctx, scene_, origin, directions.size(), [&](std::size_t i) { return directions[i]; },
        hits, config_.ray_start_offset_m, max_distance_m);
    return;
  }
  intersect_any(embree_->all, config_.query_mode, config_.coherent_rays, scene_, directions.size(),
                [&](std::size_t i) { return Ray{origin, directions[i]}; }, hits, config_.ray_start_offset_m,
                max_distance_m);
}

void RayCaster::intersect(const Eigen::Vector3f& origin, const Eigen::Matrix3f& R_world_sensor,
                          std::span<const Eigen::Vector3f> directions_sensor,
                          std::span<Eigen::Vector3f> directions_world, std::span<RayHit> hits,
                          float max_distance_m) const {
  if (directions_sensor.size() != hits.size() || directions_world.size() != hits.size())
    throw std::invalid_argument("RayCaster::intersect: directions and hits differ in size");
  if (config_.query_mode != RayQueryMode::kPacket16) {
    for (std::size_t i = 0; i < directions_sensor.size(); ++i)
      directions_world[i] = R_world_sensor * directions_sensor[i];
    intersect(origin, directions_world, hits, max_distance_m);
    return;
  }
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  if (config_.coherent_rays) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  intersect_packets_from(
      embree_->all, &ctx, scene_, origin, directions_sensor.size(),
      [&](std::size_t i) { return directions_world[i] = R_world_sensor * directions_sensor[i]; }, hits,
      config_.ray_start_offset_m, max_distance_m);
}

RayHit RayCaster::intersect(const Ray& ray, float max_distance_m) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = single_rayhit(ray, config_.ray_start_offset_m, max_distance_m);
  rtcIntersect1(embree_->all, &ctx, &rh);
  RayHit out;
  fill_hit(scene_, ray.origin, ray.direction, rh.ray.tfar, rh.hit.geomID, rh.hit.primID, out);
  return out;
}

bool RayCaster::occluded(const Ray& ray, float max_distance_m, bool shadow_casters_only) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = single_rayhit(ray, config_.ray_start_offset_m, max_distance_m);
  rtcOccluded1(shadow_casters_only ? embree_->casters : embree_->all, &ctx, &rh.ray);
  return rh.ray.tfar < 0.0f;  // Embree sets tfar to -inf on an occluded ray
}

void RayCaster::occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked, float max_distance_m,
                         bool shadow_casters_only) const {
  if (rays.size() != blocked.size())
    throw std::invalid_argument("RayCaster::occluded: rays and results differ in size");
  RTCScene s = shadow_casters_only ? embree_->casters : embree_->all;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  // Not flagged coherent: Embree's coherent packet traversal answers some shadow rays differently (hall,
  // 12:45: other thermal frames, bench_sim_realtime --digest), for a tenth of the shadow rays' time.
  alignas(64) RTCRay16 p;
  alignas(64) int valid[16];
  for (std::size_t begin = 0; begin < rays.size(); begin += 16) {
    const std::size_t n = std::min<std::size_t>(16, rays.size() - begin);
    for (std::size_t k = 0; k < 16; ++k) {
      const bool live = k < n;
      valid[k] = live ? -1 : 0;
      const Ray r = live ? rays[begin + k] : Ray{};
      p.org_x[k] = r.origin.x();
      p.org_y[k] = r.origin.y();
      p.org_z[k] = r.origin.z();
      p.dir_x[k] = r.direction.x();
      p.dir_y[k] = r.direction.y();
      p.dir_z[k] = r.direction.z();
      p.tnear[k] = config_.ray_start_offset_m;
      p.tfar[k] = max_distance_m;
      p.time[k] = 0.0f;
      p.mask[k] = 0xFFFFFFFFu;
      p.id[k] = static_cast<unsigned>(k);
      p.flags[k] = 0;
    }
    rtcOccluded16(valid, s, &ctx, &p);
    for (std::size_t k = 0; k < n; ++k) blocked[begin + k] = p.tfar[k] < 0.0f ? 1 : 0;
  }
}

std::optional<ClosestSurfacePoint> RayCaster::closest_point(const Eigen::Vector3f& point, float max_distance_m) const {
  if (!point.allFinite() || !(max_distance_m >= 0.0f)) return std::nullopt;
  alignas(16) RTCPointQuery q;
  q.x = point.x();
  q.y = point.y();
  q.z = point.z();
  q.time = 0.0f;
  q.radius = max_distance_m;
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  PointQueryState st{&scene_, {}, false};
  rtcPointQuery(embree_->all, &q, &ctx, point_query_callback, &st);
  if (!st.found) return std::nullopt;
  return st.best;
}

}  // namespace thermolio::sim
