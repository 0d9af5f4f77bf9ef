#pragma once
// Foxglove's messages as plain C++ values, member for member as in idl/foxglove.idl (Foxglove's schemas),
// so that the conversions are computed and tested without the C types idlc generates; FoxgloveCdr.hpp
// serialises them. Times stay int64 UNIX nanoseconds here and become {sec, nsec} on serialisation.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace thermolio::analyze::foxglove {

struct Pose {
  std::array<double, 3> position{0.0, 0.0, 0.0};
  std::array<double, 4> orientation_xyzw{0.0, 0.0, 0.0, 1.0};  // Foxglove's order: x, y, z, w
};

// The pose of child_frame_id in parent_frame_id: p_parent = rotation * p_child + translation.
struct FrameTransform {
  int64_t stamp_ns = 0;
  std::string parent_frame_id;
  std::string child_frame_id;
  Pose transform;  // position = translation, orientation = rotation
};

struct FrameTransforms {
  std::vector<FrameTransform> transforms;
};

struct PoseInFrame {
  int64_t stamp_ns = 0;
  std::string frame_id;
  Pose pose;
};

struct PosesInFrame {
  int64_t stamp_ns = 0;
  std::string frame_id;
  std::vector<Pose> poses;
};

// Foxglove's NumericType values (the enum's declaration order).
enum class NumericType : uint32_t {
  Unknown = 0,
  Uint8,
  Int8,
  Uint16,
  Int16,
  Uint32,
  Int32,
  Float32,
  Float64
};

struct PackedElementField {
  std::string name;
  uint32_t offset = 0;
  NumericType type = NumericType::Unknown;
};

struct PointCloud {
  int64_t stamp_ns = 0;
  std::string frame_id;
  Pose pose;  // of the points in frame_id; identity for ours (the points are already in frame_id)
  uint32_t point_stride = 0;
  std::vector<PackedElementField> fields;
  std::vector<uint8_t> data;  // little-endian, point_stride bytes per point
};

struct CompressedImage {
  int64_t stamp_ns = 0;
  std::string frame_id;
  std::vector<uint8_t> data;
  std::string format;  // "png", "jpeg"
};

}  // namespace thermolio::analyze::foxglove
