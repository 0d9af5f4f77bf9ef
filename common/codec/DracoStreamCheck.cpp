#include "common/codec/DracoStreamCheck.hpp"

#include <draco/attributes/geometry_attribute.h>
#include <draco/compression/config/compression_shared.h>
#include <draco/core/draco_types.h>

#include <array>
#include <cstring>
#include <string>

#include "common/codec/CloudAttributes.hpp"
#include "common/codec/CodecError.hpp"
#include "common/util/LittleEndian.hpp"

namespace thermolio::codec {
namespace {

// Largest kd-tree bit length our encoder can produce: 30-bit quantisation, plus one because float rounding
// may quantise the maximum to 2^30 itself.
constexpr std::uint32_t kMaxKdTreeBitLength = 31;
// Draco's kd-tree compression levels run 0..6 (KdTreeAttributesEncoder caps 10 - speed at 6).
constexpr std::uint8_t kMaxKdTreeCompressionLevel = 6;

[[noreturn]] void fail(const std::string& what) {
  throw CodecError(CodecErrorKind::kInvalidPayload, "Draco stream: " + what);
}

// Bounds-checked little-endian reader over the payload.
class StreamReader {
 public:
  explicit StreamReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  std::uint8_t u8(const char* field) {
    need(1, field);
    return bytes_[pos_++];
  }
  std::uint16_t u16(const char* field) {
    need(2, field);
    const std::uint16_t v = util::load_u16_le(bytes_.data() + pos_);
    pos_ += 2;
    return v;
  }
  std::uint32_t u32(const char* field) {
    need(4, field);
    const std::uint32_t v = util::load_u32_le(bytes_.data() + pos_);
    pos_ += 4;
    return v;
  }
  // Draco varints are LEB128; every one we write fits one byte, so a continuation bit is already wrong.
  std::uint8_t one_byte_varint(const char* field) {
    const std::uint8_t v = u8(field);
    if ((v & 0x80u) != 0) fail(std::string(field) + " is a multi-byte varint; ours are all below 128");
    return v;
  }
  bool starts_with(std::span<const std::uint8_t> expected) const {
    return bytes_.size() - pos_ >= expected.size() &&
           std::memcmp(bytes_.data() + pos_, expected.data(), expected.size()) == 0;
  }
  void skip(std::size_t n, const char* field) {
    need(n, field);
    pos_ += n;
  }

 private:
  void need(std::size_t n, const char* field) const {
    if (bytes_.size() - pos_ < n) {
      fail("ends at byte " + std::to_string(bytes_.size()) + " inside " + field);
    }
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

const CloudAttributeSpec* spec_by_unique_id(std::uint32_t unique_id) {
  for (const CloudAttributeSpec& spec : kCloudAttributes) {
    if (spec.draco_unique_id == unique_id) return &spec;
  }
  return nullptr;
}

}  // namespace

void check_draco_stream(std::span<const std::uint8_t> payload, const ContainerHeader& header) {
  StreamReader in(payload);
  static constexpr std::array<std::uint8_t, 5> kDracoMagic{'D', 'R', 'A', 'C', 'O'};
  if (!in.starts_with(kDracoMagic)) fail("does not start with \"DRACO\"");
  in.skip(kDracoMagic.size(), "magic");
  const std::uint8_t major = in.u8("version major");
  const std::uint8_t minor = in.u8("version minor");
  if (major != draco::kDracoPointCloudBitstreamVersionMajor ||
      minor != draco::kDracoPointCloudBitstreamVersionMinor) {
    fail("bitstream version " + std::to_string(major) + "." + std::to_string(minor) + ", expected " +
         std::to_string(draco::kDracoPointCloudBitstreamVersionMajor) + "." +
         std::to_string(draco::kDracoPointCloudBitstreamVersionMinor));
  }
  const std::uint8_t geometry = in.u8("encoder type");
  if (geometry != draco::POINT_CLOUD)
    fail("encoder type " + std::to_string(geometry) + " is not a point cloud");
  const std::uint8_t method = in.u8("encoder method");
  const std::uint8_t expected_method = header.method == DracoMethod::kKdTree
                                           ? std::uint8_t{draco::POINT_CLOUD_KD_TREE_ENCODING}
                                           : std::uint8_t{draco::POINT_CLOUD_SEQUENTIAL_ENCODING};
  if (method != expected_method) {
    fail("encoder method " + std::to_string(method) + ", header says " + std::to_string(expected_method));
  }
  const std::uint16_t flags = in.u16("header flags");
  if (flags != 0) fail("header flags " + std::to_string(flags) + " (metadata or unknown), expected none");

  const std::uint32_t num_points = in.u32("num_points");
  if (num_points != header.point_count) {
    fail("num_points " + std::to_string(num_points) + ", header says " + std::to_string(header.point_count));
  }
  const std::uint8_t num_decoders = in.u8("number of attributes decoders");
  if (num_decoders != 1) fail(std::to_string(num_decoders) + " attributes decoders, expected 1");

  int expected_count = 0;
  for (const CloudAttributeSpec& spec : kCloudAttributes)
    expected_count += is_present(spec, header.attribute_flags);
  const std::uint8_t num_attributes = in.one_byte_varint("number of attributes");
  if (num_attributes != expected_count) {
    fail(std::to_string(num_attributes) + " attributes, header announces " + std::to_string(expected_count));
  }
  std::array<bool, kCloudAttributes.size()> seen{};
  for (int i = 0; i < num_attributes; ++i) {
    const std::uint8_t type = in.u8("attribute type");
    const std::uint8_t data_type = in.u8("attribute data type");
    const std::uint8_t components = in.u8("attribute components");
    const std::uint8_t normalized = in.u8("attribute normalized flag");
    const std::uint8_t unique_id = in.one_byte_varint("attribute unique id");
    const CloudAttributeSpec* spec = spec_by_unique_id(unique_id);
    const std::string which =
        "attribute " + std::to_string(i) + " (unique id " + std::to_string(unique_id) + ")";
    if (spec == nullptr) fail(which + " is not one of ours");
    const std::size_t index = static_cast<std::size_t>(spec->attribute);
    if (seen[index]) fail(which + " appears twice");
    seen[index] = true;
    if (!is_present(*spec, header.attribute_flags))
      fail(which + " is " + std::string(spec->name) + ", absent from the header");
    const int expected_type =
        spec->is_position ? draco::GeometryAttribute::POSITION : draco::GeometryAttribute::GENERIC;
    if (type != expected_type || data_type != draco::DT_FLOAT32 || components != spec->components ||
        normalized != 0) {
      fail(which + " " + std::string(spec->name) + " has type " + std::to_string(type) + ", data type " +
           std::to_string(data_type) + ", " + std::to_string(components) + " components, normalized " +
           std::to_string(normalized) + "; expected " + std::to_string(expected_type) + ", float32, " +
           std::to_string(spec->components) + ", 0");
    }
  }

  if (header.method == DracoMethod::kSequential) {
    for (int i = 0; i < num_attributes; ++i) {
      const std::uint8_t decoder = in.u8("sequential decoder type");
      if (decoder != draco::SEQUENTIAL_ATTRIBUTE_ENCODER_QUANTIZATION) {
        fail("sequential decoder type " + std::to_string(decoder) + " for attribute " + std::to_string(i) +
             ", expected quantisation");
      }
    }
    return;
  }
  const std::uint8_t level = in.u8("kd-tree compression level");
  if (level > kMaxKdTreeCompressionLevel) fail("kd-tree compression level " + std::to_string(level));
  const std::uint32_t bit_length = in.u32("kd-tree bit length");
  if (bit_length > kMaxKdTreeBitLength) fail("kd-tree bit length " + std::to_string(bit_length));
  const std::uint32_t kd_points = in.u32("kd-tree point count");
  if (kd_points != header.point_count) {
    fail("kd-tree block holds " + std::to_string(kd_points) + " points, header says " +
         std::to_string(header.point_count));
  }
}

}  // namespace thermolio::codec
