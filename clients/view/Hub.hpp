#pragma once
// The gateway's state and its pages: what every rig last said (health, pose, calibration, anomalies, model)
// and one ClientQueue per connected page. A source (DdsSource live, RecordingSource for a file) feeds samples
// in; each becomes one shared frame, stored when it is part of the state a late page needs, and pushed to the
// queue of every page that shows that rig, whose `notify` then wakes that page's socket.
// Thread-safe: sources, sockets and the HTTP API call it from their own threads; `notify` is called with the
// hub's lock held and must only schedule work (never call back into the hub).
#include <dds/dds.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "clients/view/ClientQueue.hpp"
#include "clients/view/MessageJson.hpp"
#include "clients/view/ModelStore.hpp"
#include "common/status/HealthSnapshot.hpp"

namespace thermolio::view {

struct HubConfig {
  std::size_t max_waiting_scans_per_rig = 2;     // per page; more drops the oldest (a slow link)
  std::size_t max_waiting_previews_per_rig = 1;  // per page
  double rig_silent_after_s = 5.0;               // no Health for this long: the rig is shown as not alive
  bool live = true;  // false for a recording: a rig heard in the file is alive, and silence means nothing
  // Live map-tile updates per page at most this fast (a late join's model is not paced); 0: as fast as they
  // come. The daemon's own tile budget (map.tile_budget_kbit_s, 2500 by default) is for every subscriber; a
  // tablet on Wi-Fi gets scans, poses and this (ClientQueue coalesces what waits). 1200 keeps a Mid-70 page
  // (scans ~1.75 Mbit/s, previews 0.7, poses 0.2) under 4 Mbit/s (tests/bench/view/README.md).
  double page_live_tile_kbit_s = 1200.0;
  // Thermal previews per page and rig at most this often (the daemon's preview.rate_hz is for every
  // subscriber; a 640 x 512 PNG is ~75 kB, 2.4 Mbit/s at 4 Hz); 0: every one. Paced on the gateway's clock.
  double page_preview_max_hz = 1.0;
};

// What the command path needs to address a rig.
struct RigAddress {
  std::string device_id;
  dds_guid_t participant{};
};

// A rig's model for export: its tiles' Draco bytes (shared, immutable) with their stamps.
struct ModelSnapshot {
  std::string device_id, session_id;
  std::vector<StoredTile> tiles;
};

class Hub {
 public:
  using Notify = std::function<void()>;
  using Clock = std::chrono::steady_clock;

  explicit Hub(HubConfig config = {});

  // ---- sources -------------------------------------------------------------------------------------------
  void on_health(const thermolio_msg_Health& health, const dds_guid_t& participant, const Stamps& stamps);
  // The rig's Health instance is no longer alive (its daemon left or lost liveliness).
  void on_rig_lost(const std::string& device_id);
  void on_pose(const thermolio_msg_Pose& pose, const Stamps& stamps);
  void on_cloud(const thermolio_msg_Cloud& cloud, const Stamps& stamps);
  void on_tile(const thermolio_msg_MapTile& tile, const Stamps& stamps);
  void on_thermal_image(const thermolio_msg_ThermalImage& image, const Stamps& stamps);
  void on_calibration(const thermolio_msg_Calibration& calibration);
  void on_anomaly(const thermolio_msg_Anomaly& anomaly);
  // The rig no longer finds this anomaly (its instance disposed): pages drop the marker, late pages never see it.
  void on_anomaly_removed(const std::string& device_id, std::uint32_t anomaly_id);
  // A text message for every page (e.g. the recording's timeline); `coalesce_key` as in ClientQueue.
  void broadcast(const nlohmann::json& message, const std::string& coalesce_key = {});
  // Recording seek: forget every rig's model, poses and anomalies, and stop forwarding while the source
  // refills them...
  void clear_models();
  // ...then send each page the models again (a `model` sequence per rig) and forward as before.
  void resend_models();
  // Once a second: the `rigs` message to every page.
  void tick();

  // ---- pages ---------------------------------------------------------------------------------------------
  // Registers a page showing `rig` (every rig when empty) and queues what a late joiner needs: `hello`, the
  // rigs, then per rig its calibration, last pose, anomalies and the `model` sequence, nearest the rig first.
  std::shared_ptr<ClientQueue> connect(const std::string& rig, const nlohmann::json& hello, Notify notify);
  void disconnect(const std::shared_ptr<ClientQueue>& queue);
  std::size_t page_count() const;

  // ---- API -----------------------------------------------------------------------------------------------
  nlohmann::json rigs_json() const;
  std::optional<RigAddress> rig_address(const std::string& device_id) const;
  std::optional<ModelSnapshot> model(const std::string& device_id) const;
  // Per-page counters for /api/clients (bytes sent, drops): the bandwidth figures.
  nlohmann::json pages_json() const;

 private:
  struct Rig {
    status::HealthSnapshot health;
    bool has_health = false;
    bool alive = false;
    dds_guid_t participant{};
    Clock::time_point last_heard{};
    std::optional<nlohmann::json> last_pose;  // the protocol's pose message
    std::array<double, 3> position_m{0, 0, 0};
    FramePtr pose_frame, health_frame, calibration_frame;
    std::map<std::uint32_t, FramePtr> anomalies;
    ModelStore model;
  };
  struct Page {
    std::uint64_t id = 0;
    std::string rig;  // empty: every rig
    std::shared_ptr<ClientQueue> queue;
    Notify notify;
    Clock::time_point connected;
    std::map<std::string, std::int64_t> last_preview_ns;  // per rig: gateway_ns of the last preview queued
  };

  Rig& rig_locked(const std::string& device_id);
  nlohmann::json rig_json_locked(const std::string& device_id, const Rig& rig, Clock::time_point now) const;
  nlohmann::json rigs_message_locked() const;
  void queue_model_locked(Page& page, const std::string& device_id, const Rig& rig) const;
  template <typename Push>
  void for_pages_locked(const std::string& device_id, Push&& push);

  HubConfig config_;
  mutable std::mutex mutex_;
  std::map<std::string, Rig> rigs_;
  std::vector<Page> pages_;
  std::uint64_t next_page_id_ = 1;
  bool rebuilding_ = false;  // between clear_models() and resend_models()
};

}  // namespace thermolio::view
