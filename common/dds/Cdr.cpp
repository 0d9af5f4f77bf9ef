#include "common/dds/Cdr.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstring>
#include <stdexcept>

namespace thermolio::dds {
namespace {

// RTPS encapsulation identifiers (DDSI-RTPS 2.3 §10.5): plain CDR (XCDR1), big and little endian.
constexpr uint8_t kCdrBigEndian = 0x00;
constexpr uint8_t kCdrLittleEndian = 0x01;
constexpr size_t kEncapsulationBytes = 4;
constexpr uint32_t kXcdr1 = 1;

bool host_is_little_endian() {
  const uint16_t one = 1;
  uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

}  // namespace

std::vector<uint8_t> encode_cdr(const void* sample, const dds_topic_descriptor_t& descriptor) {
  dds_ostream_t os;
  dds_ostream_init(&os, 0, kXcdr1);
  dds_stream_write(&os, static_cast<const char*>(sample), descriptor.m_ops);
  // As Cyclone sends it: the body padded to a multiple of 4 bytes, and the padding length in the low two
  // bits of the options (DDS-XTypes 1.3, 7.6.3.1.2), so the bytes equal a DataWriter's exactly.
  const size_t padding = (4 - os.m_index % 4) % 4;
  std::vector<uint8_t> out(kEncapsulationBytes + os.m_index + padding, 0);
  out[0] = 0x00;
  out[1] = host_is_little_endian() ? kCdrLittleEndian : kCdrBigEndian;
  out[2] = 0x00;
  out[3] = static_cast<uint8_t>(padding);
  if (os.m_index) std::memcpy(out.data() + kEncapsulationBytes, os.m_buffer, os.m_index);
  dds_ostream_fini(&os);
  return out;
}

void decode_cdr(std::span<const uint8_t> cdr, void* sample, const dds_topic_descriptor_t& descriptor,
                const std::string& what) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument(what + ": not a " + descriptor.m_typename + " sample: " + why);
  };
  if (cdr.size() < kEncapsulationBytes) fail("shorter than the 4-byte encapsulation header");
  if (cdr[0] != 0x00 || (cdr[1] != kCdrBigEndian && cdr[1] != kCdrLittleEndian)) {
    fail("encapsulation " + std::to_string(cdr[0]) + "/" + std::to_string(cdr[1]) + " is not plain CDR");
  }
  if (cdr.size() - kEncapsulationBytes > UINT32_MAX) fail("larger than 4 GiB");
  const bool data_little = cdr[1] == kCdrLittleEndian;
  const size_t padding = cdr[3] & 0x3u;
  if (padding > cdr.size() - kEncapsulationBytes) fail("padding longer than the body");
  cdr = cdr.first(cdr.size() - padding);
  // Every Thermo-LIO type starts with a string; an empty body cannot be one (and Cyclone's normalize takes
  // no null buffer).
  if (cdr.size() == kEncapsulationBytes) fail("empty body");
  // normalize works in place (it byte-swaps), so on a copy; it checks every length against the buffer.
  std::vector<char> body(cdr.begin() + kEncapsulationBytes, cdr.end());
  const auto size = static_cast<uint32_t>(body.size());
  uint32_t offset = 0;
  if (!dds_stream_normalize_data(body.data(), &offset, size, data_little != host_is_little_endian(), kXcdr1,
                                 descriptor.m_ops)) {
    fail("malformed body (" + std::to_string(size) + " bytes)");
  }
  dds_istream_t is;
  dds_istream_init(&is, size, body.data(), kXcdr1);
  dds_stream_read(&is, static_cast<char*>(sample), descriptor.m_ops);
  dds_istream_fini(&is);
}

}  // namespace thermolio::dds
