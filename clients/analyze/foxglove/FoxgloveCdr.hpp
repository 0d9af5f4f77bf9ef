#pragma once
// Foxglove messages to their MCAP form: the schema name Foxglove recognises them by, the `omgidl` schema
// text (idl/foxglove.idl) and the serialized message (encapsulation header + XCDR1, dds::encode_cdr through
// the C types idlc generates from idl/foxglove.idl, so the layout is Cyclone's, not a hand-written one).
//
// A stamp before the UNIX epoch or past 2106 does not fit Foxglove's {uint32 sec; uint32 nsec}: encode()
// throws std::invalid_argument saying so rather than wrapping it.
#include <cstdint>
#include <string_view>
#include <vector>

#include "clients/analyze/foxglove/FoxgloveMessages.hpp"

namespace thermolio::analyze::foxglove {

// The text every Foxglove channel's schema holds (encoding "omgidl").
std::string_view schema_text();
inline constexpr std::string_view kSchemaEncoding = "omgidl";

// Schema names, exactly Foxglove's.
template <class T>
struct SchemaName;
template <>
struct SchemaName<FrameTransforms> {
  static constexpr std::string_view value = "foxglove::FrameTransforms";
};
template <>
struct SchemaName<PoseInFrame> {
  static constexpr std::string_view value = "foxglove::PoseInFrame";
};
template <>
struct SchemaName<PosesInFrame> {
  static constexpr std::string_view value = "foxglove::PosesInFrame";
};
template <>
struct SchemaName<PointCloud> {
  static constexpr std::string_view value = "foxglove::PointCloud";
};
template <>
struct SchemaName<CompressedImage> {
  static constexpr std::string_view value = "foxglove::CompressedImage";
};

std::vector<uint8_t> encode(const FrameTransforms& message);
std::vector<uint8_t> encode(const PoseInFrame& message);
std::vector<uint8_t> encode(const PosesInFrame& message);
std::vector<uint8_t> encode(const PointCloud& message);
std::vector<uint8_t> encode(const CompressedImage& message);

}  // namespace thermolio::analyze::foxglove
