#pragma once
// Samples to and from their serialized form (4-byte encapsulation header + XCDR1 body, exactly what
// Cyclone puts on the wire for our final structs and what MCAP files hold) without a DDS participant: the
// simulator writes raw sensor streams straight into MCAP, and replay reads them back.
//
//   std::vector<uint8_t> cdr = dds::encode_cdr(sample);
//   dds::Owned<thermolio_msg_RawImu> imu = dds::decode_cdr<thermolio_msg_RawImu>(cdr, "file.mcap #12");
//
// Uses Cyclone's own CDR stream code (ddsi_cdrstream.h) driven by the type's op codes, so the bytes are
// the ones a DataWriter would send. decode_cdr validates before it deserialises (Cyclone's normalize step,
// which also byte-swaps big-endian input), so hostile bytes from a file give an error, never a wild read.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/dds/Message.hpp"

namespace thermolio::dds {

// Type-erased forms, for callers that only have a descriptor.
std::vector<uint8_t> encode_cdr(const void* sample, const dds_topic_descriptor_t& descriptor);
// Fills `sample` (zeroed, sized descriptor.m_size) from `cdr`. Throws std::invalid_argument naming `what`
// and the problem (short, unknown encapsulation, malformed body); `sample` then holds nothing to free.
void decode_cdr(std::span<const uint8_t> cdr, void* sample, const dds_topic_descriptor_t& descriptor,
                const std::string& what);

template <Sample T>
std::vector<uint8_t> encode_cdr(const T& sample) {
  return encode_cdr(&sample, MessageTraits<T>::descriptor());
}

template <Sample T>
Owned<T> decode_cdr(std::span<const uint8_t> cdr, const std::string& what) {
  Owned<T> out;
  decode_cdr(cdr, out.get(), MessageTraits<T>::descriptor(), what);
  return out;
}

}  // namespace thermolio::dds
