#pragma once
// A bound, non-blocking IPv4 UDP socket that stamps each datagram with the kernel's receive time
// (SO_TIMESTAMPNS, CLOCK_REALTIME): the stamp is taken when the datagram arrives, not when the receive
// thread gets to it, which keeps scheduling delay out of the clock sync.
#include <netinet/in.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "common/livox/ByteOrder.hpp"

namespace thermolio::drivers {

// Throws std::invalid_argument for a string that is not a dotted IPv4 address.
sockaddr_in ipv4_address(const std::string& ip, std::uint16_t port);
std::string ip_string(const sockaddr_in& address);

struct ReceivedDatagram {
  std::size_t size = 0;
  sockaddr_in from{};
  std::int64_t receive_realtime_ns = 0;  // kernel stamp, or the read time if the kernel gave none
  bool truncated = false;                // larger than the buffer
};

class UdpSocket {
 public:
  UdpSocket() = default;
  // Binds ip:port (0 = ephemeral), SO_REUSEADDR (several drivers may listen to the broadcast port).
  // receive_buffer_bytes > 0 asks for that kernel buffer. Throws std::system_error naming the address.
  UdpSocket(const std::string& ip, std::uint16_t port, int receive_buffer_bytes = 0);
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  int fd() const { return fd_; }
  std::uint16_t port() const { return port_; }
  bool send_to(const sockaddr_in& to, livox::ByteSpan bytes);
  // One datagram if one is queued (never blocks).
  std::optional<ReceivedDatagram> receive(std::span<std::byte> buffer);

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace thermolio::drivers
