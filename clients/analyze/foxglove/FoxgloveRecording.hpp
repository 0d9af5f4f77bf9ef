#pragma once
// A recording copied with Foxglove's channels added: every schema, channel (topic, encoding, metadata) and
// message of the input goes to the output unchanged, in the same order, with the same sequence numbers and
// log and publish times; the FoxgloveConverter's messages follow the message each came from. Channel ids
// are renumbered (the writer assigns them); nothing refers to them by number. A Foxglove channel of one rig
// says which in its metadata ("device": the device id).
// Not copied: attachments and metadata records (our recorders write none).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "clients/analyze/foxglove/FoxgloveConfig.hpp"
#include "clients/analyze/foxglove/FoxgloveConverter.hpp"

namespace thermolio::analyze::foxglove {

struct RecordingConversion {
  uint64_t input_messages = 0;     // copied unchanged
  uint64_t foxglove_messages = 0;  // added
  std::vector<std::string> devices;
  bool device_prefix = false;  // several rigs: frames and topics carry the device id
  ConversionCounts counts;
  std::vector<std::string> notes;  // what the reader noticed (a cut input)
};

// Throws BadInput for an input that is missing, not MCAP, already converted, or holds a message that does
// not convert; any other exception (mcap::McapError, ...) is about the output. The output is removed when
// the conversion fails. `progress` (may be empty) receives a line every few seconds.
RecordingConversion convert_recording(const std::string& input_path, const std::string& output_path,
                                      const FoxgloveConfig& config,
                                      const std::function<void(const std::string&)>& progress = {});

}  // namespace thermolio::analyze::foxglove
