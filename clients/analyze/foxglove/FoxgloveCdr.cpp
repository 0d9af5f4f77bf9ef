#include "clients/analyze/foxglove/FoxgloveCdr.hpp"

#include <span>
#include <stdexcept>
#include <string>

#include "common/dds/Cdr.hpp"
#include "common/dds/Message.hpp"
#include "idl/IdlText.hpp"
#include "idl/foxglove.h"

namespace thermolio::analyze::foxglove {

namespace {

constexpr int64_t kNanosecondsPerSecond = 1'000'000'000;

static_assert(static_cast<int>(NumericType::Float32) == foxglove_FLOAT32 &&
                  static_cast<int>(NumericType::Float64) == foxglove_FLOAT64,
              "NumericType mirrors idl/foxglove.idl");

foxglove_Time time_of(int64_t stamp_ns) {
  if (stamp_ns < 0 || stamp_ns / kNanosecondsPerSecond > int64_t{UINT32_MAX}) {
    throw std::invalid_argument("stamp " + std::to_string(stamp_ns) +
                                " ns is outside Foxglove's time (uint32 seconds since the UNIX epoch)");
  }
  return {static_cast<uint32_t>(stamp_ns / kNanosecondsPerSecond),
          static_cast<uint32_t>(stamp_ns % kNanosecondsPerSecond)};
}

foxglove_Pose pose_of(const Pose& p) {
  const auto& q = p.orientation_xyzw;
  return {{p.position[0], p.position[1], p.position[2]}, {q[0], q[1], q[2], q[3]}};
}

template <class Seq, class Elem>
Seq sequence_of(std::vector<Elem>& elements) {
  return dds::borrow_sequence<Seq>(std::span(elements));
}

dds_sequence_octet bytes_of(const std::vector<uint8_t>& bytes) {
  return dds::borrow_sequence<dds_sequence_octet>(std::span(bytes));
}

}  // namespace

std::string_view schema_text() { return idl::foxglove_idl_text(); }

std::vector<uint8_t> encode(const FrameTransforms& message) {
  std::vector<foxglove_FrameTransform> transforms;
  transforms.reserve(message.transforms.size());
  for (const FrameTransform& t : message.transforms) {
    const foxglove_Pose p = pose_of(t.transform);
    transforms.push_back({time_of(t.stamp_ns), dds::borrow(t.parent_frame_id), dds::borrow(t.child_frame_id),
                          p.position, p.orientation});
  }
  foxglove_FrameTransforms m{};
  m.transforms = sequence_of<dds_sequence_foxglove_FrameTransform>(transforms);
  return dds::encode_cdr(&m, foxglove_FrameTransforms_desc);
}

std::vector<uint8_t> encode(const PoseInFrame& message) {
  foxglove_PoseInFrame m{};
  m.timestamp = time_of(message.stamp_ns);
  m.frame_id = dds::borrow(message.frame_id);
  m.pose = pose_of(message.pose);
  return dds::encode_cdr(&m, foxglove_PoseInFrame_desc);
}

std::vector<uint8_t> encode(const PosesInFrame& message) {
  std::vector<foxglove_Pose> poses;
  poses.reserve(message.poses.size());
  for (const Pose& p : message.poses) poses.push_back(pose_of(p));
  foxglove_PosesInFrame m{};
  m.timestamp = time_of(message.stamp_ns);
  m.frame_id = dds::borrow(message.frame_id);
  m.poses = sequence_of<dds_sequence_foxglove_Pose>(poses);
  return dds::encode_cdr(&m, foxglove_PosesInFrame_desc);
}

std::vector<uint8_t> encode(const PointCloud& message) {
  std::vector<foxglove_PackedElementField> fields;
  fields.reserve(message.fields.size());
  for (const PackedElementField& f : message.fields) {
    fields.push_back({dds::borrow(f.name), f.offset, static_cast<foxglove_NumericType>(f.type)});
  }
  foxglove_PointCloud m{};
  m.timestamp = time_of(message.stamp_ns);
  m.frame_id = dds::borrow(message.frame_id);
  m.pose = pose_of(message.pose);
  m.point_stride = message.point_stride;
  m.fields = sequence_of<dds_sequence_foxglove_PackedElementField>(fields);
  m.data = bytes_of(message.data);
  return dds::encode_cdr(&m, foxglove_PointCloud_desc);
}

std::vector<uint8_t> encode(const CompressedImage& message) {
  foxglove_CompressedImage m{};
  m.timestamp = time_of(message.stamp_ns);
  m.frame_id = dds::borrow(message.frame_id);
  m.data = bytes_of(message.data);
  m.format = dds::borrow(message.format);
  return dds::encode_cdr(&m, foxglove_CompressedImage_desc);
}

}  // namespace thermolio::analyze::foxglove
