// A LiDAR host address that is not (yet) on this machine, or a port another process holds, must not stop the
// daemon: the driver reports ERROR naming the address and binds as soon as it can.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>

#include "daemon/drivers/lidar/LivoxDriver.hpp"
#include "tests/unit/daemon/drivers/lidar/LinkTestSupport.hpp"

namespace thermolio::test {
namespace {

drivers::LidarCallbacks no_callbacks() { return {[](const drivers::LidarPacket&) {}, [](const drivers::ImuReading&) {}}; }

TEST(LivoxDriverBind, AddressNotOnThisMachineIsAnErrorNamingItNotAnException) {
  drivers::LivoxDriverConfig config = fast_driver_config();
  config.host_address = "192.0.2.1";  // TEST-NET-1 (RFC 5737): never assigned to a host
  drivers::LivoxDriver driver(config, no_callbacks());
  ASSERT_NO_THROW(driver.start());
  const auto status = driver.status();
  ASSERT_EQ(status.size(), 2u);
  EXPECT_EQ(status[0].state, thermolio_msg_SENSOR_ERROR);
  EXPECT_NE(status[0].detail.find("192.0.2.1"), std::string::npos) << status[0].detail;
  EXPECT_NE(status[0].detail.find("sensors.lidar.host_address"), std::string::npos) << status[0].detail;
  EXPECT_EQ(status[1].state, thermolio_msg_SENSOR_ERROR) << "the IMU shares the link";
  const auto t0 = std::chrono::steady_clock::now();
  driver.stop();  // the retry wait ends promptly
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(1500));
}

TEST(LivoxDriverBind, TakenPortIsRetriedUntilFree) {
  // Hold an ephemeral port on loopback, as another process would, and make it the driver's command port.
  const int holder = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(holder, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(holder, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  socklen_t length = sizeof address;
  ASSERT_EQ(::getsockname(holder, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const std::uint16_t port = ntohs(address.sin_port);

  drivers::LivoxDriverConfig config = fast_driver_config();
  config.cmd_port = port;
  drivers::LivoxDriver driver(config, no_callbacks());
  driver.start();
  EXPECT_EQ(driver.status()[0].state, thermolio_msg_SENSOR_ERROR);
  EXPECT_NE(driver.status()[0].detail.find(std::to_string(port)), std::string::npos) << driver.status()[0].detail;
  EXPECT_EQ(driver.ports().cmd, 0u);

  ::close(holder);  // the port is free: the next retry binds it and the driver searches
  ASSERT_TRUE(wait_until([&] { return driver.status()[0].state == thermolio_msg_SENSOR_SEARCHING; }, 6.0))
      << driver.status()[0].detail;
  EXPECT_EQ(driver.ports().cmd, port);
  driver.stop();
}

}  // namespace
}  // namespace thermolio::test
