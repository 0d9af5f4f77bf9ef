// The shared UDP socket over loopback: a datagram goes out and comes back with its sender, size and a kernel
// receive stamp; receives do not block; bad addresses and busy ports are refused naming the address.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <set>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "common/net/UdpSocket.hpp"

namespace thermolio::net {
namespace {

std::int64_t realtime_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

TEST(UdpSocket, ADatagramArrivesWithItsSenderSizeAndAKernelStamp) {
  UdpSocket receiver("127.0.0.1", 0);
  UdpSocket sender("127.0.0.1", 0, {.non_blocking = true});
  ASSERT_TRUE(receiver.is_open());
  ASSERT_NE(receiver.port(), 0);
  const std::vector<std::byte> payload{std::byte{1}, std::byte{2}, std::byte{3}};
  const std::int64_t before_ns = realtime_ns();
  ASSERT_TRUE(sender.send_to(ipv4_address("127.0.0.1", receiver.port()), payload));
  std::array<std::byte, 16> buffer{};
  const auto d = receiver.receive(buffer, 1000);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->size, payload.size());
  EXPECT_FALSE(d->truncated);
  EXPECT_EQ(buffer[2], std::byte{3});
  EXPECT_EQ(endpoint_string(d->from), "127.0.0.1:" + std::to_string(sender.port()));
  EXPECT_GE(d->receive_realtime_ns, before_ns - 1'000'000);  // same clock, small slack for its granularity
  EXPECT_LE(d->receive_realtime_ns, realtime_ns() + 1'000'000);
}

TEST(UdpSocket, ALargerDatagramThanTheBufferIsMarkedTruncated) {
  UdpSocket receiver("127.0.0.1", 0);
  UdpSocket sender("127.0.0.1", 0);
  ASSERT_TRUE(sender.send_to(ipv4_address("127.0.0.1", receiver.port()), std::vector<std::byte>(64)));
  std::array<std::byte, 8> small{};
  const auto d = receiver.receive(small, 1000);
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->truncated);
}

TEST(UdpSocket, ReceivingWithNothingQueuedReturnsAtOnceOrAfterTheTimeout) {
  UdpSocket socket("127.0.0.1", 0);
  std::array<std::byte, 8> buffer{};
  EXPECT_FALSE(socket.receive(buffer).has_value());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(socket.receive(buffer, 50).has_value());
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(45));
}

TEST(UdpSocket, BadAddressesAndBusyPortsAreRefusedNamingTheAddress) {
  EXPECT_THROW(ipv4_address("not-an-ip", 1), std::invalid_argument);
  EXPECT_THROW(UdpSocket("256.0.0.1", 0), std::invalid_argument);
  try {
    UdpSocket("192.0.2.1", 0);  // TEST-NET-1: not an address of this machine
    FAIL() << "bound an address the machine does not have";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("192.0.2.1:0"), std::string::npos) << e.what();
  }
}

// Two drivers in one process (or two tests at once) must never share an ephemeral port: with SO_REUSEADDR on
// both, Linux may give the second bind(0) the first one's port and unicast then reaches only one of them.
TEST(UdpSocket, AnEphemeralPortIsNeverShared) {
  std::vector<UdpSocket> sockets;
  std::set<std::uint16_t> ports;
  for (int i = 0; i < 500; ++i) {
    sockets.emplace_back("127.0.0.1", 0, UdpSocketOptions{.share_port = i % 2 == 0});
    EXPECT_TRUE(ports.insert(sockets.back().port()).second) << "port " << sockets.back().port() << " given twice";
  }
  // A fixed port is shared only when both sides ask for it.
  EXPECT_THROW(UdpSocket("127.0.0.1", sockets[0].port(), {.share_port = true}), std::system_error);
  UdpSocket shared("127.0.0.1", 0);
  const std::uint16_t fixed = shared.port();
  shared = UdpSocket();
  UdpSocket first("127.0.0.1", fixed, {.share_port = true});
  EXPECT_NO_THROW(UdpSocket("127.0.0.1", fixed, {.share_port = true}));
  EXPECT_THROW(UdpSocket("127.0.0.1", fixed), std::system_error);
}

TEST(UdpSocket, MovingHandsTheDescriptorOver) {
  UdpSocket a("127.0.0.1", 0);
  const int fd = a.fd();
  const std::uint16_t port = a.port();
  UdpSocket b(std::move(a));
  EXPECT_FALSE(a.is_open());  // NOLINT(bugprone-use-after-move): the moved-from state is the point
  EXPECT_EQ(b.fd(), fd);
  EXPECT_EQ(b.port(), port);
  EXPECT_EQ(ip_string(ipv4_address("10.1.2.3", 9)), "10.1.2.3");
}

}  // namespace
}  // namespace thermolio::net
