#pragma once
// A bound IPv4 UDP socket for the emulator (POSIX sockets: nothing packaged is smaller for plain datagrams).
#include <netinet/in.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "common/livox/ByteOrder.hpp"

namespace thermolio::sim {

// Throws std::invalid_argument for a string that is not a dotted IPv4 address.
sockaddr_in ipv4_address(const std::string& ip, std::uint16_t port);
std::string to_string(const sockaddr_in& address);  // "127.0.0.1:65000"

class UdpEndpoint {
 public:
  UdpEndpoint() = default;
  // Binds ip:port (port 0 = ephemeral). Throws std::system_error naming the address on failure.
  UdpEndpoint(const std::string& ip, std::uint16_t port);
  ~UdpEndpoint();
  UdpEndpoint(UdpEndpoint&& other) noexcept;
  UdpEndpoint& operator=(UdpEndpoint&& other) noexcept;
  UdpEndpoint(const UdpEndpoint&) = delete;
  UdpEndpoint& operator=(const UdpEndpoint&) = delete;

  bool is_open() const { return fd_ >= 0; }
  std::uint16_t port() const { return port_; }
  void enable_broadcast();
  // false when the kernel refused the datagram (buffer full, no route): UDP may drop, the caller counts.
  bool send_to(const sockaddr_in& to, livox::ByteSpan bytes);
  // Waits up to timeout_ms (0 = poll) for one datagram; nullopt on timeout. The datagram is in buffer.
  std::optional<std::size_t> receive(std::span<std::byte> buffer, sockaddr_in& from, int timeout_ms);

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace thermolio::sim
