#include "common/codec/ThermalCloudCodec.hpp"

#include <draco/attributes/geometry_attribute.h>
#include <draco/attributes/point_attribute.h>
#include <draco/compression/config/compression_shared.h>
#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/core/encoder_buffer.h>
#include <draco/point_cloud/point_cloud.h>

#include <cmath>
#include <cstring>
#include <string>

#include "common/codec/CloudAttributes.hpp"
#include "common/codec/CloudContainer.hpp"
#include "common/codec/DracoStreamCheck.hpp"
#include "common/codec/Quantisation.hpp"

namespace thermolio::codec {
namespace {

static_assert(sizeof(std::array<float, 3>) == 3 * sizeof(float),
              "positions are copied as packed float triples");

constexpr int kMinDracoSpeed = 0;
constexpr int kMaxDracoSpeed = 10;

std::span<const float> column_of(const ThermalCloud& cloud, const CloudAttributeSpec& spec) {
  if (spec.is_position) {
    return {reinterpret_cast<const float*>(cloud.position_m.data()), cloud.position_m.size() * 3};
  }
  return cloud.*spec.column;
}

// Sizes `cloud`'s column to n points and returns it as floats to fill.
std::span<float> resize_column(ThermalCloud& cloud, const CloudAttributeSpec& spec, std::size_t n) {
  if (spec.is_position) {
    cloud.position_m.resize(n);
    return {reinterpret_cast<float*>(cloud.position_m.data()), n * 3};
  }
  std::vector<float>& column = cloud.*spec.column;
  column.resize(n);
  return column;
}

draco::GeometryAttribute::Type draco_type_of(const CloudAttributeSpec& spec) {
  return spec.is_position ? draco::GeometryAttribute::POSITION : draco::GeometryAttribute::GENERIC;
}

void check_options(const EncodeOptions& options) {
  for (const CloudAttributeSpec& spec : kCloudAttributes) {
    const double precision = options.*spec.precision;
    if (!(std::isfinite(precision) && precision > 0.0)) {
      throw CodecError(CodecErrorKind::kInvalidOptions,
                       "EncodeOptions::" + std::string(spec.precision_option) + " = " +
                           std::to_string(precision) + " must be a positive finite number");
    }
  }
  if (options.speed < kMinDracoSpeed || options.speed > kMaxDracoSpeed) {
    throw CodecError(CodecErrorKind::kInvalidOptions,
                     "EncodeOptions::speed = " + std::to_string(options.speed) + " is outside Draco's 0..10");
  }
}

void check_cloud(const ThermalCloud& cloud) {
  const std::size_t n = cloud.size();
  if (n > kMaxEncodablePointCount) {
    throw CodecError(CodecErrorKind::kInvalidCloud, "cloud of " + std::to_string(n) + " points exceeds " +
                                                        std::to_string(kMaxEncodablePointCount) +
                                                        "; split it into tiles");
  }
  for (const CloudAttributeSpec& spec : kCloudAttributes) {
    const std::span<const float> values = column_of(cloud, spec);
    const std::size_t points = values.size() / static_cast<std::size_t>(spec.components);
    if (!spec.is_position && points != 0 && points != n) {
      throw CodecError(CodecErrorKind::kInvalidCloud,
                       std::string(spec.name) + " has " + std::to_string(points) + " values for " +
                           std::to_string(n) + " points (must be 0 or one per point)");
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      // Draco would quantise NaN or infinity to garbage (its float-to-int cast is undefined for them).
      if (!std::isfinite(values[i])) {
        const std::size_t point = i / static_cast<std::size_t>(spec.components);
        throw CodecError(CodecErrorKind::kInvalidCloud, std::string(spec.name) + " of point " +
                                                            std::to_string(point) + " is " +
                                                            std::to_string(values[i]) + ", not finite");
      }
    }
  }
}

[[noreturn]] void fail_payload(const std::string& what) {
  throw CodecError(CodecErrorKind::kInvalidPayload, what);
}

// Copies Draco's decoded attribute into our column, trusting none of its sizes.
void copy_attribute(const draco::PointAttribute& att, const CloudAttributeSpec& spec, std::size_t n,
                    std::span<float> out) {
  const std::string name(spec.name);
  if (att.attribute_type() != draco_type_of(spec) || att.data_type() != draco::DT_FLOAT32 ||
      att.num_components() != spec.components) {
    fail_payload("decoded " + name + " has type " + std::to_string(att.attribute_type()) + ", data type " +
                 std::to_string(att.data_type()) + ", " + std::to_string(att.num_components()) +
                 " components");
  }
  const auto stride = static_cast<std::size_t>(spec.components) * sizeof(float);
  if (att.byte_stride() != static_cast<std::int64_t>(stride) || att.byte_offset() != 0 ||
      att.buffer() == nullptr) {
    fail_payload("decoded " + name + " has an unexpected memory layout");
  }
  const std::size_t values = att.size();
  const std::size_t buffer_values = static_cast<std::size_t>(att.buffer()->data_size()) / stride;
  if (att.is_mapping_identity()) {
    if (values < n || buffer_values < n) {
      fail_payload("decoded " + name + " holds " + std::to_string(values) + " values for " +
                   std::to_string(n) + " points");
    }
    std::memcpy(out.data(), att.GetAddress(draco::AttributeValueIndex(0)), n * stride);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const draco::AttributeValueIndex avi = att.mapped_index(draco::PointIndex(static_cast<std::uint32_t>(i)));
    if (avi.value() >= values || avi.value() >= buffer_values) {
      fail_payload("decoded " + name + " maps point " + std::to_string(i) + " to value " +
                   std::to_string(avi.value()) + " of " + std::to_string(values));
    }
    std::memcpy(out.data() + i * static_cast<std::size_t>(spec.components), att.GetAddress(avi), stride);
  }
}

}  // namespace

EncodedCloud encode(const ThermalCloud& cloud, const EncodeOptions& options) {
  check_options(options);
  check_cloud(cloud);
  const std::size_t n = cloud.size();

  EncodedCloud out;
  EncodeReport& report = out.report;
  report.point_count = static_cast<std::uint32_t>(n);
  report.method = options.keep_order ? DracoMethod::kSequential : DracoMethod::kKdTree;

  ContainerHeader header;
  header.attribute_flags = attribute_flags_of(cloud);
  header.method = report.method;
  header.point_count = static_cast<std::uint32_t>(n);

  draco::PointCloud pc;
  pc.set_num_points(static_cast<draco::PointIndex::ValueType>(n));
  struct Planned {
    int att_id;
    int bits;
  };
  std::vector<Planned> planned;
  for (const CloudAttributeSpec& spec : kCloudAttributes) {
    if (!is_present(spec, header.attribute_flags)) continue;
    const std::span<const float> values = column_of(cloud, spec);
    AttributeReport& attribute_report = report.*spec.report;
    attribute_report.present = true;
    attribute_report.requested_precision = options.*spec.precision;
    report.raw_float32_bytes += values.size_bytes();
    if (n == 0) continue;

    const AttributeExtent extent = measure_extent(values, spec.components);
    if (!std::isfinite(extent.extent)) {
      throw CodecError(CodecErrorKind::kInvalidCloud,
                       std::string(spec.name) + " spans more than float32 can represent");
    }
    const QuantisationChoice choice = choose_quantisation(attribute_report.requested_precision, extent);
    attribute_report.quantisation_bits = choice.bits;
    attribute_report.max_error_bound = choice.max_error_bound;
    attribute_report.extent = extent.extent;
    attribute_report.precision_met = choice.precision_met;

    draco::GeometryAttribute ga;
    ga.Init(draco_type_of(spec), nullptr, static_cast<std::uint8_t>(spec.components), draco::DT_FLOAT32,
            false, static_cast<std::int64_t>(sizeof(float)) * spec.components, 0);
    const int att_id = pc.AddAttribute(ga, true, static_cast<draco::AttributeValueIndex::ValueType>(n));
    if (att_id < 0) {
      throw CodecError(CodecErrorKind::kDracoFailure,
                       "Draco refused to add attribute " + std::string(spec.name));
    }
    draco::PointAttribute* att = pc.attribute(att_id);
    att->set_unique_id(spec.draco_unique_id);
    att->buffer()->Write(0, values.data(), values.size_bytes());
    planned.push_back({att_id, choice.bits});
  }

  if (n == 0) {
    out.bytes = write_container(header, {});
    report.encoded_bytes = out.bytes.size();
    return out;
  }

  draco::ExpertEncoder encoder(pc);
  encoder.SetSpeedOptions(options.speed, options.speed);
  encoder.SetEncodingMethod(options.keep_order ? draco::POINT_CLOUD_SEQUENTIAL_ENCODING
                                               : draco::POINT_CLOUD_KD_TREE_ENCODING);
  for (const Planned& p : planned) encoder.SetAttributeQuantization(p.att_id, p.bits);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeToBuffer(&buffer);
  if (!status.ok()) {
    throw CodecError(CodecErrorKind::kDracoFailure,
                     "Draco failed to encode " + std::to_string(n) + " points: " + status.error_msg_string());
  }
  out.bytes =
      write_container(header, std::span(reinterpret_cast<const std::uint8_t*>(buffer.data()), buffer.size()));
  report.encoded_bytes = out.bytes.size();
  return out;
}

ThermalCloud decode(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
  const ContainerHeader header = read_container_header(bytes, options);
  ThermalCloud cloud;
  if (header.point_count == 0) return cloud;

  const std::span<const std::uint8_t> payload = bytes.subspan(kContainerHeaderSize);
  check_draco_stream(payload, header);

  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(payload.data()), payload.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodePointCloudFromBuffer(&buffer);
  if (!decoded.ok())
    fail_payload("Draco could not decode the stream: " + decoded.status().error_msg_string());
  const std::unique_ptr<draco::PointCloud> pc = std::move(decoded).value();
  if (pc == nullptr) fail_payload("Draco returned no point cloud");
  // Our encoder's streams end where Draco stops reading; bytes after that were appended by someone else.
  if (buffer.remaining_size() != 0) {
    fail_payload(std::to_string(buffer.remaining_size()) + " bytes follow the end of the Draco stream");
  }

  const std::size_t n = header.point_count;
  if (pc->num_points() != n) {
    fail_payload("Draco decoded " + std::to_string(pc->num_points()) + " points, header says " +
                 std::to_string(n));
  }
  int expected_attributes = 0;
  for (const CloudAttributeSpec& spec : kCloudAttributes) {
    if (!is_present(spec, header.attribute_flags)) continue;
    ++expected_attributes;
    const draco::PointAttribute* att = pc->GetAttributeByUniqueId(spec.draco_unique_id);
    if (att == nullptr) fail_payload("Draco stream has no " + std::string(spec.name) + " attribute");
    const std::span<float> column = resize_column(cloud, spec, n);
    copy_attribute(*att, spec, n, column);
    // A stream we wrote cannot hold these (our encoder refuses them), but a crafted quantisation range can.
    for (std::size_t i = 0; i < column.size(); ++i) {
      if (!std::isfinite(column[i])) {
        fail_payload("decoded " + std::string(spec.name) + " of point " +
                     std::to_string(i / static_cast<std::size_t>(spec.components)) + " is not finite");
      }
    }
  }
  if (pc->num_attributes() != expected_attributes) {
    fail_payload("Draco decoded " + std::to_string(pc->num_attributes()) + " attributes, header announces " +
                 std::to_string(expected_attributes));
  }
  return cloud;
}

}  // namespace thermolio::codec
