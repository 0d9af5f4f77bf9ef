// The Livox link over loopback UDP, both ends (prints figures, never fails on time):
//  1. driver receive + parse: type-2 packets blasted at the driver's data port at 1x, 10x and 20x the
//     Avia's 2500 packets/s (240 000 pts/s), and unpaced; points delivered, loss, and the receive
//     thread's CPU, hence points/s per core;
//  2. emulator send cost at Avia rate (points + 200 Hz IMU, analytic sphere source): the paced sender's
//     CPU as % of one core, and the synchronous packet maker's rate (the simulator's as-fast-as-possible
//     mode) on one core.
//   build/bin/bench_livox_udp [seconds per step]
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <thread>
#include <vector>

#include "common/net/UdpSocket.hpp"
#include "daemon/drivers/lidar/LivoxDriver.hpp"
#include "sim/livox/AnalyticSources.hpp"
#include "sim/livox/LivoxEmulator.hpp"
#include "sim/livox/LivoxPacketMaker.hpp"
#include "tests/unit/daemon/drivers/lidar/LinkTestSupport.hpp"

using namespace thermolio;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kAviaPacketsPerSecond = 2500.0;  // 240 000 pts/s in 96-point type-2 packets

using test::wait_until;

drivers::LivoxDriverConfig driver_config() {
  drivers::LivoxDriverConfig c = test::loopback_driver_config();
  c.reconnect_after_s = 5.0;
  return c;
}

sim::LivoxEmulatorConfig emulator_config(std::uint16_t broadcast_port) {
  return test::loopback_emulator_config(livox::DeviceType::kAvia, broadcast_port);
}

struct Consumer {
  std::atomic<std::uint64_t> points{0};
  std::atomic<std::uint64_t> packets{0};
  drivers::LidarCallbacks callbacks() {
    return {[this](const drivers::LidarPacket& p) {
              points += p.parsed->points.size();
              ++packets;
            },
            [](const drivers::ImuReading&) {}};
  }
};

void bench_receive(double seconds) {
  std::printf("\n1. driver receive + parse over loopback UDP (type 2, 96 points, 1362 bytes per packet)\n");
  std::printf("   %-10s %12s %12s %8s %12s %14s %10s\n", "offered", "packets/s", "points/s", "loss %",
              "rx thread %", "points/s/core", "x Avia");
  // A real (emulated) device for discovery, handshake and heartbeats, sampling at a trickle (10 packets/s)
  // so the link stays up; the load comes from a blaster on the same host address.
  Consumer consumer;
  drivers::LivoxDriver driver(driver_config(), consumer.callbacks());
  driver.start();
  sim::SphereSource sphere(sim::avia_scan_pattern_config());
  auto ec = emulator_config(driver.ports().broadcast);
  ec.shot_rate_hz = 960.0;
  sim::LivoxEmulator device(ec, sphere);
  device.start();
  if (!wait_until([&] { return driver.status()[0].state == thermolio_msg_SENSOR_STREAMING; }, 5.0)) {
    std::printf("   driver did not reach STREAMING: %s\n", driver.status()[0].detail.c_str());
    return;
  }
  // 256 distinct packets from the maker; each send gets its own increasing stamp.
  sim::LivoxPacketMaker maker(emulator_config(0), sphere, nullptr);
  std::vector<livox::Bytes> pool;
  for (std::uint64_t n = 0; n < 256; ++n) pool.push_back(maker.point_packet(n, 0));
  net::UdpSocket blaster("127.0.0.1", 0);
  const sockaddr_in to = net::ipv4_address("127.0.0.1", driver.ports().data);
  std::uint64_t stamp_ns = 1'000'000'000'000;

  for (double multiple : {1.0, 10.0, 20.0, 0.0}) {
    const double rate = multiple * kAviaPacketsPerSecond;  // 0 = unpaced
    const std::uint64_t points_before = consumer.points;
    const std::uint64_t packets_before = consumer.packets;
    const double cpu_before = driver.receive_thread_cpu_s();
    std::uint64_t sent = 0;
    const auto start = Clock::now();
    auto next = start;
    const auto step = rate > 0 ? std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(8.0 / rate))
                               : Clock::duration::zero();
    while (Clock::now() - start < std::chrono::duration<double>(seconds)) {
      for (int k = 0; k < 8; ++k, ++sent) {  // 8 packets per pacing step
        livox::Bytes& p = pool[sent % pool.size()];
        for (int b = 0; b < 8; ++b) p[10 + b] = static_cast<std::byte>(stamp_ns >> (8 * b));
        stamp_ns += 400'000;
        blaster.send_to(to, p);
      }
      if (rate > 0) {
        next += step;
        std::this_thread::sleep_until(next);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // drain
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count() - 0.2;
    const double cpu_s = driver.receive_thread_cpu_s() - cpu_before;
    const double packets = static_cast<double>(consumer.packets - packets_before);
    const double points = static_cast<double>(consumer.points - points_before);
    const double loss = sent ? 100.0 * (1.0 - packets / static_cast<double>(sent)) : 0.0;
    char offered[32];
    if (rate > 0) {
      std::snprintf(offered, sizeof offered, "%.0fx Avia", multiple);
    } else {
      std::snprintf(offered, sizeof offered, "unpaced");
    }
    std::printf("   %-10s %12.0f %12.0f %8.2f %12.1f %14.0f %10.1f\n", offered, packets / wall_s, points / wall_s,
                std::max(0.0, loss), 100.0 * cpu_s / wall_s, cpu_s > 0 ? points / cpu_s : 0.0,
                cpu_s > 0 ? points / cpu_s / 240'000.0 : 0.0);
  }
  std::printf("   (points/s/core = points delivered per second of receive-thread CPU: recvmsg + kernel stamp,\n"
              "    parse, loss count, clock sync, callback; x Avia = that over 240 000 pts/s; target >= 10x)\n");
}

void bench_send(double seconds) {
  std::printf("\n2. emulator at Avia rate (240 000 pts/s type 2 + 200 Hz IMU, sphere source)\n");
  drivers::LivoxDriver driver(driver_config(), {});
  driver.start();
  sim::SphereSource sphere(sim::avia_scan_pattern_config());
  sim::StationaryImuSource imu;
  sim::LivoxEmulator device(emulator_config(driver.ports().broadcast), sphere, &imu);
  device.start();
  if (!wait_until([&] { return driver.status()[0].state == thermolio_msg_SENSOR_STREAMING; }, 5.0)) {
    std::printf("   driver did not reach STREAMING\n");
    return;
  }
  const auto before = device.counters();
  const auto start = Clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const auto after = device.counters();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu_s = after.send_thread_cpu_s - before.send_thread_cpu_s;
  const auto lidar = driver.status()[0];
  std::printf("   point packets/s sent   %10.0f  (skipped late %lu, send failures %lu)\n",
              static_cast<double>(after.point_packets_sent - before.point_packets_sent) / wall_s,
              static_cast<unsigned long>(after.packets_skipped_late), static_cast<unsigned long>(after.send_failures));
  std::printf("   IMU packets/s sent     %10.0f\n",
              static_cast<double>(after.imu_packets_sent - before.imu_packets_sent) / wall_s);
  std::printf("   sender CPU             %10.1f %% of one core (make + sendto + pacing)\n", 100.0 * cpu_s / wall_s);
  std::printf("   send lateness          min %.1f us, max %.1f us\n", after.min_send_lateness_s * 1e6,
              after.max_send_lateness_s * 1e6);
  std::printf("   driver: received %lu, dropped %lu, malformed %lu\n", static_cast<unsigned long>(lidar.received),
              static_cast<unsigned long>(lidar.dropped), static_cast<unsigned long>(lidar.malformed));

  // The synchronous maker alone, as the as-fast-as-possible mode uses it.
  sim::LivoxPacketMaker maker(emulator_config(0), sphere, &imu);
  std::uint64_t n = 0;
  std::size_t bytes = 0;
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < std::chrono::duration<double>(seconds)) {
    for (int k = 0; k < 100; ++k) bytes += maker.point_packet(n++, 0).size();
  }
  const double make_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("   packet maker alone     %10.0f packets/s on one core = %.1f x Avia (%.1f us/packet, %zu B)\n",
              static_cast<double>(n) / make_s, static_cast<double>(n) / make_s / kAviaPacketsPerSecond,
              1e6 * make_s / static_cast<double>(n), bytes / n);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 2.0;
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 0) load[0] = -1;
  std::printf("bench_livox_udp: %.1f s per step, load average %.2f\n", seconds, load[0]);
  bench_receive(seconds);
  bench_send(seconds);
  return 0;
}
