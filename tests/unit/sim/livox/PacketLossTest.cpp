// The emulator's simulated link loss (thermolio-sim --live --lidar-packet-loss): the fraction it leaves out
// is within binomial bounds, exactly the packets PacketLoss names (the ones a recording with the same seed
// lacks), and the driver accounts for every one of them as dropped from the device's stamp gaps.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/livox/PacketLoss.hpp"
#include "tests/unit/daemon/drivers/lidar/LinkTestSupport.hpp"

namespace thermolio::test {
namespace {

std::int64_t stamp_of(const livox::Bytes& packet) {
  return static_cast<std::int64_t>(livox::load_u64_le(packet.data() + 10));
}

TEST(LivoxLinkLoss, EmulatorLosesThePacketsPacketLossNamesAndTheDriverCountsThem) {
  constexpr double kLoss = 0.1;
  Link link(livox::DeviceType::kAvia, [](sim::LivoxEmulatorConfig& c) {
    c.record_sent = true;
    c.packet_loss_fraction = kLoss;
    c.packet_loss_seed = 99;
  });
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0)) << link.lidar().detail;
  ASSERT_TRUE(wait_until([&] { return link.recorder.point_count() > 2000; }, 5.0));
  link.emulator->stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));

  const auto sent = link.emulator->sent_point_packets();
  const auto counters = link.emulator->counters();
  ASSERT_GT(sent.size(), 2000u);
  const double offered = double(sent.size() + counters.packets_lost_simulated);
  EXPECT_NEAR(double(counters.packets_lost_simulated), offered * kLoss,
              5 * std::sqrt(offered * kLoss * (1 - kLoss)));
  // Which ones: packet n carries the stamp of shot n * F; none of the sent ones is one PacketLoss names,
  // and between the first and the last sent every index PacketLoss spares was sent.
  const sim::PacketLoss loss(kLoss, 99);
  sim::LivoxPacketMaker maker(link.emulator_config, link.points, nullptr);
  std::set<std::uint64_t> sent_index;
  for (const auto& p : sent) {
    const std::uint64_t shot = first_shot_of(link.emulator_config, link.points, stamp_of(p));
    ASSERT_EQ(shot % maker.shots_per_packet(), 0u);
    const std::uint64_t n = shot / maker.shots_per_packet();
    EXPECT_FALSE(loss.lost(n)) << "packet " << n << " should have been lost";
    sent_index.insert(n);
  }
  std::uint64_t spared = 0, lost_within = 0;
  for (std::uint64_t n = *sent_index.begin(); n <= *sent_index.rbegin(); ++n) {
    spared += !loss.lost(n);
    lost_within += loss.lost(n);
  }
  EXPECT_EQ(spared, sent_index.size());
  // The driver sees the gaps in the device stamps: everything lost on purpose (and nothing else on an idle
  // loopback, give or take the kernel's own drops) is counted as dropped.
  const auto lidar = link.lidar();
  EXPECT_GE(lidar.dropped, lost_within * 9 / 10);
  EXPECT_LE(lidar.dropped, lost_within + sent.size() / 10);
}

}  // namespace
}  // namespace thermolio::test
