#pragma once
// The project's one UDP socket: a bound IPv4 datagram socket (POSIX; nothing packaged is smaller for plain
// datagrams), used by the daemon's Livox driver and the simulator's Livox emulator alike.
//
// Why here: common/ is pure computation (no sockets, no threads), so the socket cannot live beside the Livox
// protocol in common/livox; and the driver (daemon/) and the emulator (sim/) must not depend on each other.
// common/net is the small I/O library between them: its own target (thermolio_common_net), holding sockets
// and nothing else, so the rest of common/ stays free of them.
//
// Every datagram received is stamped with the kernel's receive time (SO_TIMESTAMPNS, CLOCK_REALTIME): the
// stamp is taken when the datagram arrives, not when the receiving thread gets to it, which keeps scheduling
// delay out of the driver's clock sync. Not thread-safe: one thread owns a socket.
#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace thermolio::net {

// Throws std::invalid_argument for a string that is not a dotted IPv4 address.
sockaddr_in ipv4_address(const std::string& ip, std::uint16_t port);
std::string ip_string(const sockaddr_in& address);        // "127.0.0.1"
std::string endpoint_string(const sockaddr_in& address);  // "127.0.0.1:65000"

struct UdpSocketOptions {
  int receive_buffer_bytes = 0;  // > 0: ask the kernel for this receive buffer
  // Sends too never wait: a full send buffer refuses the datagram (send_to returns false) instead of
  // blocking the thread. Receives never block either way.
  bool non_blocking = false;
  // SO_REUSEADDR: other sockets may bind the same port (several drivers listening to one broadcast port).
  // Only for a fixed port: with it, Linux may hand an ephemeral bind (port 0) a port that another sharing
  // socket already holds, and unicast datagrams then go to whichever bound last.
  bool share_port = false;
};

struct ReceivedDatagram {
  std::size_t size = 0;
  sockaddr_in from{};
  std::int64_t receive_realtime_ns = 0;  // kernel stamp, or the read time if the kernel gave none
  bool truncated = false;                // larger than the buffer
};

class UdpSocket {
 public:
  UdpSocket() = default;
  // Binds ip:port (port 0 = ephemeral); SO_REUSEADDR only with options.share_port and a fixed port.
  // Throws std::invalid_argument for a bad address, std::system_error naming ip:port when the socket cannot
  // be made or bound.
  UdpSocket(const std::string& ip, std::uint16_t port, const UdpSocketOptions& options = {});
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }                // for poll() over several sockets
  std::uint16_t port() const { return port_; }  // the bound port (the kernel's choice for port 0)
  // SO_BROADCAST: lets send_to() address a broadcast address.
  void enable_broadcast();
  // false when the kernel refused the datagram (buffer full, no route): UDP may drop, the caller counts.
  bool send_to(const sockaddr_in& to, std::span<const std::byte> bytes);
  // One datagram if one is queued (never blocks); its bytes are in buffer.
  std::optional<ReceivedDatagram> receive(std::span<std::byte> buffer);
  // Waits up to timeout_ms (0 = poll) for one datagram; nullopt on timeout.
  std::optional<ReceivedDatagram> receive(std::span<std::byte> buffer, int timeout_ms);

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace thermolio::net
