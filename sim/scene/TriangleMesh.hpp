#pragma once
// Triangles of one surface in the world frame: primitives tessellated here, meshes read with Assimp (OBJ,
// PLY and whatever else Assimp reads). Triangles wind counter-clockwise seen from outside, so
// (v1 - v0) x (v2 - v0) is the outward normal, the direction the surface radiates into and the sun must
// come from to heat it.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene/SceneDescription.hpp"

namespace thermolio::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Eigen::Vector3f> normals;  // unit outward normal per triangle

  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);  // also computes the normal
  void append(const TriangleMesh& other);
};

// The surface's triangles in the world frame (pose, scale and repeat applied). Throws SceneError naming the
// scene file and the surface's "file" key when a mesh cannot be read or has no triangles.
TriangleMesh build_surface_mesh(const SurfaceSpec& spec, const std::string& scene_file,
                                std::size_t surface_index);

// Local shapes, centred on the origin, before any pose.
TriangleMesh make_box(const Eigen::Vector3d& size_m);
TriangleMesh make_plane(double size_x_m, double size_y_m);                        // normal +z
TriangleMesh make_cylinder(double radius_m, double height_m, int segments, bool caps);  // axis z
TriangleMesh make_sphere(double radius_m, int segments);

// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3f closest_point_on_triangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                                          const Eigen::Vector3f& b, const Eigen::Vector3f& c);
// Distance from p to the nearest point of the mesh (brute force: for validation, not per ray).
float distance_to_mesh(const TriangleMesh& mesh, const Eigen::Vector3f& p);

// R = Rz(yaw) Ry(pitch) Rx(roll) from [roll, pitch, yaw] in degrees.
Eigen::Matrix3d rotation_from_rpy_deg(const Eigen::Vector3d& rotation_deg);

}  // namespace thermolio::sim
