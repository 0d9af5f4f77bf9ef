#include <gtest/gtest.h>

#include "clients/view/Hub.hpp"
#include "tests/unit/clients/view/ViewSamples.hpp"

namespace thermolio::view {
namespace {

using test::HealthSample;
using test::PoseSample;
using test::TileSample;
using test::wall_voxels;

struct Parsed {
  bool binary;
  nlohmann::json header;
  std::string payload;
};

Parsed parse_frame(const FramePtr& f) {
  if (!f->binary) return {false, nlohmann::json::parse(f->bytes), {}};
  const auto* b = reinterpret_cast<const std::uint8_t*>(f->bytes.data());
  const std::uint32_t n = b[0] | (b[1] << 8) | (b[2] << 16) | (std::uint32_t(b[3]) << 24);
  return {true, nlohmann::json::parse(f->bytes.substr(4, n)), f->bytes.substr(4 + n)};
}

std::vector<Parsed> drain_parsed(ClientQueue& q) {
  std::vector<Parsed> out;
  while (FramePtr f = q.pop()) out.push_back(parse_frame(f));
  return out;
}

std::vector<std::string> types(const std::vector<Parsed>& messages) {
  std::vector<std::string> out;
  for (const Parsed& m : messages) out.push_back(m.header["type"]);
  return out;
}

TEST(Hub, ALatePageGetsTheWholeModelNearestTheRigFirstWithTheBytesUntouched) {
  Hub hub;
  TileSample far(10, 0, 0, 1, wall_voxels(40.0f, 30, 12.0f));
  TileSample near(1, 0, 0, 4, wall_voxels(4.5f, 20, 25.0f));
  hub.on_tile(far.msg, {});
  hub.on_tile(near.msg, {});
  PoseSample pose("rig-a", 5.0, 1.0, 0.5);
  hub.on_pose(pose.msg, {});

  int notified = 0;
  auto q = hub.connect("", {{"type", "hello"}}, [&] { ++notified; });
  EXPECT_GE(notified, 1);
  const std::vector<Parsed> got = drain_parsed(*q);
  EXPECT_EQ(types(got),
            (std::vector<std::string>{"hello", "rigs", "pose", "model", "tile", "tile", "model"}));
  EXPECT_EQ(got[3].header["phase"], "begin");
  EXPECT_EQ(got[3].header["tiles"], 2);
  EXPECT_EQ(got[4].header["key"], nlohmann::json::array({1, 0, 0}));  // nearest the rig at x = 5 m
  EXPECT_EQ(got[4].header["revision"], 4);
  EXPECT_EQ(got[4].payload, std::string(near.draco.begin(), near.draco.end()));
  EXPECT_EQ(got[5].payload, std::string(far.draco.begin(), far.draco.end()));
  EXPECT_EQ(got[6].header["phase"], "end");
}

TEST(Hub, LiveTilesReachEveryPageOfThatRigAndOnlyTheNewestRevisionIsKept) {
  Hub hub;
  auto all = hub.connect("", {{"type", "hello"}}, {});
  auto only_b = hub.connect("rig-b", {{"type", "hello"}}, {});
  drain_parsed(*all);
  drain_parsed(*only_b);
  TileSample r1(0, 0, 0, 1, wall_voxels(0.0f, 5, 10.0f));
  TileSample r2(0, 0, 0, 2, wall_voxels(0.0f, 6, 11.0f));
  TileSample stale(0, 0, 0, 1, wall_voxels(0.0f, 7, 12.0f));
  hub.on_tile(r1.msg, {});
  hub.on_tile(r2.msg, {});
  hub.on_tile(stale.msg, {});
  const std::vector<Parsed> got = drain_parsed(*all);
  // r1 was still waiting when r2 came: replaced in place. The first tile of a session announces it.
  ASSERT_EQ(types(got), (std::vector<std::string>{"model", "model", "tile"}));
  EXPECT_EQ(got[2].header["revision"], 2);
  EXPECT_TRUE(drain_parsed(*only_b).empty());
  const auto model = hub.model("rig-a");
  ASSERT_TRUE(model);
  ASSERT_EQ(model->tiles.size(), 1u);
  EXPECT_EQ(model->tiles[0].revision, 2u);
}

TEST(Hub, ListsRigsFromTheirHealthWithProtocolWords) {
  Hub hub;
  HealthSample health("rig-a");
  dds_guid_t guid{};
  guid.v[0] = 7;
  hub.on_health(health.msg, guid, {});
  const nlohmann::json rigs = hub.rigs_json();
  ASSERT_EQ(rigs.size(), 1u);
  EXPECT_EQ(rigs[0]["device_id"], "rig-a");
  EXPECT_EQ(rigs[0]["alive"], true);
  EXPECT_EQ(rigs[0]["state"], "running");
  EXPECT_EQ(rigs[0]["lio_status"], "not_started");
  EXPECT_EQ(rigs[0]["sensors"][0]["state"], "not_configured");
  EXPECT_EQ(rigs[0]["sensors"][0]["dropped"], 2);
  EXPECT_TRUE(rigs[0]["last_pose"].is_null());
  const auto address = hub.rig_address("rig-a");
  ASSERT_TRUE(address);
  EXPECT_EQ(address->participant.v[0], 7);
  EXPECT_FALSE(hub.rig_address("rig-z"));
  hub.on_rig_lost("rig-a");
  EXPECT_EQ(hub.rigs_json()[0]["alive"], false);
}

TEST(Hub, AModelSequenceKeepsItsTilesBetweenItsMarkersEvenWhenOneWasWaiting) {
  Hub hub;
  TileSample t(0, 0, 0, 1, wall_voxels(0.0f, 5, 10.0f));
  hub.on_tile(t.msg, {});
  auto q = hub.connect("", {{"type", "hello"}}, {});  // the tile waits in q's model sequence
  hub.resend_models();                                // a second sequence while the first still waits
  std::vector<std::string> order;
  for (const Parsed& m : drain_parsed(*q))
    if (m.header["type"] == "model" || m.header["type"] == "tile")
      order.push_back(m.header["type"].get<std::string>() +
                      (m.header.contains("phase") ? ":" + m.header["phase"].get<std::string>() : ""));
  EXPECT_EQ(order,
            (std::vector<std::string>{"model:begin", "model:end", "model:begin", "tile", "model:end"}));
}

TEST(Hub, PreviewsArePacedPerPageAndRig) {
  HubConfig config;
  config.page_preview_max_hz = 1.0;
  Hub hub(config);
  auto q = hub.connect("", {{"type", "hello"}}, {});
  drain_parsed(*q);
  const std::string device = "rig-a", encoding = "png";
  std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G'};
  thermolio_msg_ThermalImage image{};
  image.device_id = dds::borrow(device);
  image.encoding = dds::borrow(encoding);
  image.data = dds::borrow_sequence<dds_sequence_octet>(std::span(png));
  int received = 0;
  // 4 Hz from the rig for 3 s: a page gets one a second.
  for (int i = 0; i < 12; ++i) {
    image.frame_number = std::uint64_t(i);
    hub.on_thermal_image(image, {0, 1'000'000'000 + std::int64_t(i) * 250'000'000});
    for (const Parsed& m : drain_parsed(*q)) received += m.header["type"] == "thermal_image";
  }
  EXPECT_EQ(received, 3);
}

TEST(Hub, ClearAndResendGiveEveryPageTheModelAgain) {
  Hub hub;
  auto q = hub.connect("", {{"type", "hello"}}, {});
  TileSample t(0, 0, 0, 1, wall_voxels(0.0f, 5, 10.0f));
  hub.on_tile(t.msg, {});
  drain_parsed(*q);
  hub.clear_models();
  EXPECT_EQ(hub.model("rig-a")->tiles.size(), 0u);
  hub.on_tile(t.msg, {});
  hub.resend_models();
  const std::vector<Parsed> got = drain_parsed(*q);
  // Nothing is forwarded while the state is rebuilt; then one whole model sequence.
  EXPECT_EQ(types(got), (std::vector<std::string>{"model", "tile", "model"}));
  EXPECT_EQ(got[0].header["tiles"], 1);
  hub.disconnect(q);
  EXPECT_EQ(hub.page_count(), 0u);
}

TEST(Hub, ARemovedAnomalyLeavesEveryPageAndALatePageNeverSeesIt) {
  Hub hub;
  HealthSample health("rig-a");
  hub.on_health(health.msg, dds_guid_t{}, {});
  auto early = hub.connect("", {{"type", "hello"}}, [] {});
  drain_parsed(*early);
  std::string device = "rig-a", session = "s1";
  thermolio_msg_Anomaly a{};
  a.device_id = device.data();
  a.session_id = session.data();
  a.kind = thermolio_msg_ANOMALY_MOISTURE;
  a.area_m2 = 0.2;
  a.delta_temperature_c = -1.5;
  for (std::uint32_t id : {7u, 8u}) {
    a.anomaly_id = id;
    hub.on_anomaly(a);
  }
  auto got = drain_parsed(*early);
  ASSERT_EQ(types(got), (std::vector<std::string>{"anomaly", "anomaly"}));

  hub.on_anomaly_removed("rig-a", 7);
  got = drain_parsed(*early);
  ASSERT_EQ(types(got), (std::vector<std::string>{"anomaly_removed"}));
  EXPECT_EQ(got[0].header["device_id"], "rig-a");
  EXPECT_EQ(got[0].header["anomaly_id"], 7);

  // A page connecting now hears of anomaly 8 only.
  auto late = hub.connect("", {{"type", "hello"}}, [] {});
  std::vector<int> ids;
  for (const Parsed& m : drain_parsed(*late)) {
    if (m.header["type"] == "anomaly") ids.push_back(m.header["anomaly_id"]);
    EXPECT_NE(m.header["type"], "anomaly_removed");
  }
  EXPECT_EQ(ids, std::vector<int>{8});

  // An update still queued for a slow page is replaced by the removal, not delivered after it.
  a.anomaly_id = 8;
  hub.on_anomaly(a);
  hub.on_anomaly_removed("rig-a", 8);
  got = drain_parsed(*late);
  ASSERT_EQ(types(got), (std::vector<std::string>{"anomaly_removed"}));
}

}  // namespace
}  // namespace thermolio::view
