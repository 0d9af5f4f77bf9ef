#pragma once
// The MCAP layout of every Thermo-LIO recording, whoever writes it (thermolio-record from DDS,
// thermolio-sim --record straight from the simulator): one "omgidl" schema per IDL type (the IDL text, so
// Foxglove and @mcap/core can decode), one "cdr" channel per (DDS topic, device) whose topic is the DDS
// topic name and whose metadata says device_id, dds_topic and qos, and per-channel sequence numbers.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>

#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapWriter.hpp"

namespace thermolio::recording {

class TopicChannels {
 public:
  // `writer` must be open and outlive this object; call reset() after reopening it on a new file.
  explicit TopicChannels(mcap::McapWriter& writer) : writer_(&writer) {}

  // Registers schema and channel on first use.
  uint16_t channel(const dds::TopicSpec& topic, const std::string& device_id);
  // Writes one serialized sample (encapsulation header + CDR). Throws mcap::McapError on an I/O error.
  void write(const dds::TopicSpec& topic, const std::string& device_id, int64_t log_time_ns, int64_t publish_time_ns,
             std::span<const uint8_t> cdr);
  // A catalogue message, serialized here.
  template <dds::Message T>
  void write(const T& sample, const std::string& device_id, int64_t log_time_ns) {
    const auto cdr = dds::encode_cdr(sample);
    write(dds::topic_spec(dds::MessageTraits<T>::topic), device_id, log_time_ns, log_time_ns, cdr);
  }

  // Forget schemas, channels and sequences (the writer was reopened on a new file).
  void reset();

 private:
  mcap::McapWriter* writer_;
  std::map<std::string, uint16_t> schemas_;                           // type name -> id
  std::map<std::pair<std::string, std::string>, uint16_t> channels_;  // (topic, device) -> id
  std::map<uint16_t, uint32_t> sequence_;
};

}  // namespace thermolio::recording
