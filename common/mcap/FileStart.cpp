#include "common/mcap/FileStart.hpp"

#include <algorithm>

#include "common/mcap/ByteReader.hpp"
#include "common/mcap/McapError.hpp"
#include "common/mcap/Opcode.hpp"
#include "common/mcap/RecordDecoder.hpp"
#include "common/util/LittleEndian.hpp"

namespace thermolio::mcap {

FileStart read_file_start(const ByteSource& source) {
  ByteVector scratch;
  const std::uint64_t size = source.size();
  if (size < kMagic.size() || !std::ranges::equal(source.read(0, kMagic.size(), scratch), kMagic)) {
    throw McapError(source.name(), "not an MCAP file: it does not begin with the MCAP magic (file has " +
                                       std::to_string(size) + " bytes)");
  }
  FileStart start;
  const std::uint64_t at = kMagic.size();
  const auto fail = [&](const std::string& why) {
    start.error = source.name().string() + ": offset " + std::to_string(at) + ": " + why;
    return start;
  };
  if (size - at < kRecordPrefixBytes) return fail("incomplete Header record");
  const ByteSpan prefix = source.read(at, kRecordPrefixBytes, scratch);
  const auto op = static_cast<std::uint8_t>(prefix[0]);
  if (op != static_cast<std::uint8_t>(Opcode::Header)) {
    return fail("expected a Header record after the magic, found " + std::string(opcode_name(op)));
  }
  const std::uint64_t length = util::load_u64_le(prefix.data() + 1);
  if (length > size - at - kRecordPrefixBytes) return fail("incomplete Header record");
  try {
    start.header =
        parse_header(source.read(at + kRecordPrefixBytes, static_cast<std::size_t>(length), scratch));
  } catch (const FormatError& e) {
    return fail(e.what());
  }
  start.data_start = at + kRecordPrefixBytes + length;
  return start;
}

}  // namespace thermolio::mcap
