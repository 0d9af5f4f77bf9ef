#pragma once
// Reads tests/data/livox-sdk/*.transcript: a Livox SDK1 session recorded on the wire (see the file's header
// for how). One datagram per line, "SECONDS SRC_PORT DST_PORT HEX"; '#' starts a comment line.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/livox/CommandFrame.hpp"

namespace thermolio::test {

struct TranscriptDatagram {
  double t_s = 0;
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  std::vector<std::byte> bytes;

  bool is_command_frame() const { return !bytes.empty() && bytes[0] == std::byte{0xAA}; }
  // A frame the device sent (its command port 65000 is the source), not one of the host's.
  bool from_device() const { return src_port == 65000; }
  livox::Frame frame() const { return livox::decode_frame(livox::ByteSpan(bytes.data(), bytes.size())); }
};

inline std::vector<std::byte> bytes_from_hex(const std::string& hex, const std::string& where) {
  if (hex.size() % 2 != 0) throw std::runtime_error(where + ": odd number of hex digits");
  std::vector<std::byte> out;
  out.reserve(hex.size() / 2);
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    out.push_back(static_cast<std::byte>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

inline std::vector<TranscriptDatagram> read_livox_transcript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<TranscriptDatagram> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    TranscriptDatagram d;
    std::string hex;
    if (!(fields >> d.t_s >> d.src_port >> d.dst_port >> hex)) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected SECONDS SRC DST HEX");
    }
    d.bytes = bytes_from_hex(hex, path + ":" + std::to_string(number));
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace thermolio::test
