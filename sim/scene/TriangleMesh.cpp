#include "sim/scene/TriangleMesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/scene/SceneError.hpp"

namespace thermolio::sim {

void TriangleMesh::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  triangles.push_back({a, b, c});
  const Eigen::Vector3f n = (vertices[b] - vertices[a]).cross(vertices[c] - vertices[a]);
  const float len = n.norm();
  normals.push_back(len > 0.0f ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitZ());
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
}

namespace {
std::uint32_t add_vertex(TriangleMesh& m, double x, double y, double z) {
  m.vertices.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

// A quad a b c d counter-clockwise seen from outside.
void add_quad(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.add_triangle(a, b, c);
  m.add_triangle(a, c, d);
}

TriangleMesh load_mesh_file(const SurfaceSpec& spec, const std::string& scene_file, std::size_t index) {
  const std::string key = "surfaces[" + std::to_string(index) + "].file";
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      spec.mesh_path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw SceneError(scene_file, key,
                     "cannot read mesh '" + spec.mesh_path + "': " + importer.GetErrorString());
  TriangleMesh out;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* mesh = scene->mMeshes[mi];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
      add_vertex(out, mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the triangulation
      out.add_triangle(base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]);
    }
  }
  if (out.triangles.empty()) throw SceneError(scene_file, key, "mesh '" + spec.mesh_path + "' has no triangles");
  return out;
}
}  // namespace

TriangleMesh make_box(const Eigen::Vector3d& size_m) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size_m;
  // Vertex i has x = +-h by bit 0, y by bit 1, z by bit 2.
  for (int i = 0; i < 8; ++i)
    add_vertex(m, (i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  add_quad(m, 0, 2, 3, 1);  // -z
  add_quad(m, 4, 5, 7, 6);  // +z
  add_quad(m, 0, 1, 5, 4);  // -y
  add_quad(m, 2, 6, 7, 3);  // +y
  add_quad(m, 0, 4, 6, 2);  // -x
  add_quad(m, 1, 3, 7, 5);  // +x
  return m;
}

TriangleMesh make_plane(double size_x_m, double size_y_m) {
  TriangleMesh m;
  const double hx = 0.5 * size_x_m, hy = 0.5 * size_y_m;
  add_quad(m, add_vertex(m, -hx, -hy, 0), add_vertex(m, hx, -hy, 0), add_vertex(m, hx, hy, 0),
           add_vertex(m, -hx, hy, 0));
  return m;
}

TriangleMesh make_cylinder(double radius_m, double height_m, int segments, bool caps) {
  TriangleMesh m;
  const double hz = 0.5 * height_m;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments;
    add_vertex(m, radius_m * std::cos(a), radius_m * std::sin(a), -hz);  // 2i
    add_vertex(m, radius_m * std::cos(a), radius_m * std::sin(a), hz);   // 2i + 1
  }
  const auto s = static_cast<std::uint32_t>(segments);
  for (std::uint32_t i = 0; i < s; ++i) {
    const std::uint32_t j = (i + 1) % s;
    add_quad(m, 2 * i, 2 * j, 2 * j + 1, 2 * i + 1);
  }
  if (caps) {
    const std::uint32_t bottom = add_vertex(m, 0, 0, -hz), top = add_vertex(m, 0, 0, hz);
    for (std::uint32_t i = 0; i < s; ++i) {
      const std::uint32_t j = (i + 1) % s;
      m.add_triangle(bottom, 2 * j, 2 * i);
      m.add_triangle(top, 2 * i + 1, 2 * j + 1);
    }
  }
  return m;
}

TriangleMesh make_sphere(double radius_m, int segments) {
  TriangleMesh m;
  const int rings = std::max(2, segments / 2);
  // Latitude rings from the south pole (ring 0) to the north pole (ring `rings`), poles shared.
  const std::uint32_t south = add_vertex(m, 0, 0, -radius_m);
  for (int r = 1; r < rings; ++r) {
    const double lat = -0.5 * std::numbers::pi + std::numbers::pi * r / rings;
    for (int i = 0; i < segments; ++i) {
      const double lon = 2.0 * std::numbers::pi * i / segments;
      add_vertex(m, radius_m * std::cos(lat) * std::cos(lon), radius_m * std::cos(lat) * std::sin(lon),
                 radius_m * std::sin(lat));
    }
  }
  const std::uint32_t north = add_vertex(m, 0, 0, radius_m);
  const auto s = static_cast<std::uint32_t>(segments);
  auto at = [s](int ring, std::uint32_t i) { return 1 + static_cast<std::uint32_t>(ring - 1) * s + i % s; };
  for (std::uint32_t i = 0; i < s; ++i) {
    m.add_triangle(south, at(1, i + 1), at(1, i));
    m.add_triangle(north, at(rings - 1, i), at(rings - 1, i + 1));
    for (int r = 1; r + 1 < rings; ++r) add_quad(m, at(r, i), at(r, i + 1), at(r + 1, i + 1), at(r + 1, i));
  }
  return m;
}

Eigen::Matrix3d rotation_from_rpy_deg(const Eigen::Vector3d& rotation_deg) {
  const Eigen::Vector3d r = rotation_deg * (std::numbers::pi / 180.0);
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TriangleMesh build_surface_mesh(const SurfaceSpec& spec, const std::string& scene_file, std::size_t index) {
  TriangleMesh local;
  double scale = 1.0;
  switch (spec.shape) {
    case SurfaceShape::kBox: local = make_box(spec.size_m); break;
    case SurfaceShape::kPlane: local = make_plane(spec.size_m.x(), spec.size_m.y()); break;
    case SurfaceShape::kCylinder: local = make_cylinder(spec.radius_m, spec.height_m, spec.segments, spec.caps); break;
    case SurfaceShape::kSphere: local = make_sphere(spec.radius_m, spec.segments); break;
    case SurfaceShape::kMesh:
      local = load_mesh_file(spec, scene_file, index);
      scale = spec.scale;
      break;
  }
  const Eigen::Matrix3d r = rotation_from_rpy_deg(spec.rotation_deg);
  TriangleMesh world;
  for (int k = 0; k < spec.repeat_count; ++k) {
    TriangleMesh copy;
    const Eigen::Vector3d t = spec.position_m + k * spec.repeat_step_m;
    for (const Eigen::Vector3f& v : local.vertices)
      copy.vertices.push_back((t + r * (scale * v.cast<double>())).cast<float>());
    copy.triangles = local.triangles;
    for (const Eigen::Vector3f& n : local.normals) copy.normals.push_back((r * n.cast<double>()).cast<float>().normalized());
    world.append(copy);
  }
  return world;
}

Eigen::Vector3f closest_point_on_triangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                                          const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return a;
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0f && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0f && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + (d2 / (d2 - d6)) * ac;
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const float denom = 1.0f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

float distance_to_mesh(const TriangleMesh& mesh, const Eigen::Vector3f& p) {
  float best = std::numeric_limits<float>::infinity();
  for (const auto& tri : mesh.triangles)
    best = std::min(best, (closest_point_on_triangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                                     mesh.vertices[tri[2]]) - p).norm());
  return best;
}

}  // namespace thermolio::sim
