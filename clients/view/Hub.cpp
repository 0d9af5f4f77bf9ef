#include "clients/view/Hub.hpp"

#include <algorithm>
#include <utility>

#include "common/dds/Message.hpp"

namespace thermolio::view {
namespace {

std::string tile_queue_key(const std::string& device_id, const std::string& session_id, const TileIndex& k) {
  return device_id + '\n' + session_id + '\n' + std::to_string(k[0]) + ',' + std::to_string(k[1]) + ',' +
         std::to_string(k[2]);
}

nlohmann::json model_marker(const std::string& device_id, const std::string& session_id, const char* phase,
                            std::size_t tiles) {
  return {{"type", "model"},
          {"device_id", device_id},
          {"session_id", session_id},
          {"phase", phase},
          {"tiles", tiles}};
}

// The health message: the rig's Health as `thermolio-ctl status` shows it, enum words in protocol form.
nlohmann::json health_message(const status::HealthSnapshot& h, const Stamps& stamps) {
  nlohmann::json j = status::to_json(h);
  j["type"] = "health";
  j["lio_status"] = protocol_word(j["lio_status"].get<std::string>());
  for (auto& s : j["sensors"]) s["state"] = protocol_word(s["state"].get<std::string>());
  j["source_ns"] = stamps.source_ns;
  j["gateway_ns"] = stamps.gateway_ns;
  return j;
}

}  // namespace

Hub::Hub(HubConfig config) : config_(config) {}

Hub::Rig& Hub::rig_locked(const std::string& device_id) { return rigs_[device_id]; }

template <typename Push>
void Hub::for_pages_locked(const std::string& device_id, Push&& push) {
  if (rebuilding_) return;  // a seek refills the state; resend_models() tells the pages
  for (Page& page : pages_) {
    if (!page.rig.empty() && page.rig != device_id) continue;
    push(*page.queue);
    if (page.notify) page.notify();
  }
}

void Hub::on_health(const thermolio_msg_Health& msg, const dds_guid_t& participant, const Stamps& stamps) {
  const status::HealthSnapshot snapshot = status::from_message(msg);
  std::lock_guard lock(mutex_);
  Rig& rig = rig_locked(snapshot.device_id);
  rig.health = snapshot;
  rig.has_health = true;
  rig.alive = true;
  rig.participant = participant;
  rig.last_heard = Clock::now();
  rig.health_frame = text_frame(health_message(snapshot, stamps));
  const FramePtr frame = rig.health_frame;
  for_pages_locked(snapshot.device_id,
                   [&](ClientQueue& q) { q.push_control(frame, "health\n" + snapshot.device_id); });
}

void Hub::on_rig_lost(const std::string& device_id) {
  std::lock_guard lock(mutex_);
  if (auto it = rigs_.find(device_id); it != rigs_.end()) it->second.alive = false;
}

void Hub::on_pose(const thermolio_msg_Pose& pose, const Stamps& stamps) {
  const std::string device_id(dds::view(pose.device_id));
  nlohmann::json j = pose_json(pose, stamps);
  std::lock_guard lock(mutex_);
  Rig& rig = rig_locked(device_id);
  rig.position_m = {pose.position_m.x, pose.position_m.y, pose.position_m.z};
  rig.pose_frame = text_frame(j);
  rig.last_pose = std::move(j);
  const FramePtr frame = rig.pose_frame;
  for_pages_locked(device_id, [&](ClientQueue& q) { q.push_control(frame, "pose\n" + device_id); });
}

void Hub::on_cloud(const thermolio_msg_Cloud& cloud, const Stamps& stamps) {
  const std::string device_id(dds::view(cloud.device_id));
  const FramePtr frame = binary_frame(cloud_header(cloud, stamps), dds::elements(cloud.draco));
  std::lock_guard lock(mutex_);
  rig_locked(device_id);
  for_pages_locked(device_id, [&](ClientQueue& q) {
    q.push_droppable(frame, "scan\n" + device_id, config_.max_waiting_scans_per_rig);
  });
}

void Hub::on_thermal_image(const thermolio_msg_ThermalImage& image, const Stamps& stamps) {
  const std::string device_id(dds::view(image.device_id));
  const FramePtr frame = binary_frame(thermal_image_header(image, stamps), dds::elements(image.data));
  const auto min_interval_ns =
      config_.page_preview_max_hz > 0 ? static_cast<std::int64_t>(1e9 / config_.page_preview_max_hz) : 0;
  std::lock_guard lock(mutex_);
  rig_locked(device_id);
  if (rebuilding_) return;
  for (Page& page : pages_) {
    if (!page.rig.empty() && page.rig != device_id) continue;
    // A few milliseconds of slack: previews at exactly the maximum rate are not halved by jitter.
    const auto last = page.last_preview_ns.find(device_id);
    if (last != page.last_preview_ns.end() && stamps.gateway_ns - last->second < min_interval_ns * 95 / 100)
      continue;
    page.last_preview_ns[device_id] = stamps.gateway_ns;
    page.queue->push_droppable(frame, "image\n" + device_id, config_.max_waiting_previews_per_rig);
    if (page.notify) page.notify();
  }
}

void Hub::on_tile(const thermolio_msg_MapTile& tile, const Stamps& stamps) {
  const std::string device_id(dds::view(tile.device_id));
  const std::string session_id(dds::view(tile.session_id));
  const nlohmann::json header = tile_header(tile, stamps);
  StoredTile stored;
  stored.key = {tile.tile_ix, tile.tile_iy, tile.tile_iz};
  stored.revision = tile.revision;
  stored.stamp_ns = tile.stamp_ns;
  stored.tile_size_m = tile.tile_size_m;
  stored.voxel_count = tile.voxel_count;
  stored.frame = binary_frame(header, dds::elements(tile.draco));
  stored.payload_offset = stored.frame->bytes.size() - tile.draco._length;
  const FramePtr frame = stored.frame;
  const TileIndex key = stored.key;

  std::lock_guard lock(mutex_);
  Rig& rig = rig_locked(device_id);
  const ModelStore::Update update = rig.model.update(session_id, std::move(stored));
  if (update == ModelStore::Update::kIgnored) return;
  const FramePtr begin = update == ModelStore::Update::kNewSession
                             ? text_frame(model_marker(device_id, session_id, "begin", 0))
                             : nullptr;
  const FramePtr end = update == ModelStore::Update::kNewSession
                           ? text_frame(model_marker(device_id, session_id, "end", 0))
                           : nullptr;
  const std::string queue_key = tile_queue_key(device_id, session_id, key);
  for_pages_locked(device_id, [&](ClientQueue& q) {
    // A new session: the page clears the rig's old model, then the new session's tiles follow as they come.
    if (begin) {
      q.push_marker(begin);
      q.push_marker(end);
    }
    q.push_tile(frame, queue_key, /*in_place=*/true, /*paced=*/true);
  });
}

void Hub::on_calibration(const thermolio_msg_Calibration& calibration) {
  const std::string device_id(dds::view(calibration.device_id));
  const FramePtr frame = text_frame(calibration_json(calibration));
  std::lock_guard lock(mutex_);
  Rig& rig = rig_locked(device_id);
  rig.calibration_frame = frame;
  for_pages_locked(device_id, [&](ClientQueue& q) { q.push_control(frame, "calibration\n" + device_id); });
}

void Hub::on_anomaly(const thermolio_msg_Anomaly& anomaly) {
  const std::string device_id(dds::view(anomaly.device_id));
  const FramePtr frame = text_frame(anomaly_json(anomaly));
  std::lock_guard lock(mutex_);
  Rig& rig = rig_locked(device_id);
  rig.anomalies[anomaly.anomaly_id] = frame;
  const std::string key = "anomaly\n" + device_id + '\n' + std::to_string(anomaly.anomaly_id);
  for_pages_locked(device_id, [&](ClientQueue& q) { q.push_control(frame, key); });
}

void Hub::on_anomaly_removed(const std::string& device_id, std::uint32_t anomaly_id) {
  const FramePtr frame =
      text_frame(nlohmann::json{{"type", "anomaly_removed"}, {"device_id", device_id}, {"anomaly_id", anomaly_id}});
  std::lock_guard lock(mutex_);
  Rig& rig = rig_locked(device_id);
  rig.anomalies.erase(anomaly_id);
  // The same key as the anomaly's: a removal replaces an update still waiting in a slow page's queue.
  const std::string key = "anomaly\n" + device_id + '\n' + std::to_string(anomaly_id);
  for_pages_locked(device_id, [&](ClientQueue& q) { q.push_control(frame, key); });
}

void Hub::broadcast(const nlohmann::json& message, const std::string& coalesce_key) {
  const FramePtr frame = text_frame(message);
  std::lock_guard lock(mutex_);
  for (Page& page : pages_) {
    page.queue->push_control(frame, coalesce_key);
    if (page.notify) page.notify();
  }
}

void Hub::clear_models() {
  std::lock_guard lock(mutex_);
  rebuilding_ = true;
  for (auto& [device_id, rig] : rigs_) {
    rig.model.clear();
    rig.anomalies.clear();
    rig.last_pose.reset();
    rig.pose_frame.reset();
  }
}

void Hub::resend_models() {
  std::lock_guard lock(mutex_);
  rebuilding_ = false;
  for (Page& page : pages_) {
    for (const auto& [device_id, rig] : rigs_) {
      if (!page.rig.empty() && page.rig != device_id) continue;
      if (rig.health_frame) page.queue->push_control(rig.health_frame, "health\n" + device_id);
      if (rig.calibration_frame) page.queue->push_control(rig.calibration_frame, "calibration\n" + device_id);
      if (rig.pose_frame) page.queue->push_control(rig.pose_frame, "pose\n" + device_id);
      for (const auto& [id, frame] : rig.anomalies)
        page.queue->push_control(frame, "anomaly\n" + device_id + '\n' + std::to_string(id));
      queue_model_locked(page, device_id, rig);
    }
    if (page.notify) page.notify();
  }
}

void Hub::tick() {
  std::lock_guard lock(mutex_);
  const FramePtr frame = text_frame(rigs_message_locked());
  for (Page& page : pages_) {
    page.queue->push_control(frame, "rigs");
    if (page.notify) page.notify();
  }
}

void Hub::queue_model_locked(Page& page, const std::string& device_id, const Rig& rig) const {
  const std::vector<const StoredTile*> tiles = rig.model.nearest_first(rig.position_m);
  const std::string& session = rig.model.session_id();
  page.queue->push_marker(text_frame(model_marker(device_id, session, "begin", tiles.size())));
  for (const StoredTile* t : tiles)
    page.queue->push_tile(t->frame, tile_queue_key(device_id, session, t->key), /*in_place=*/false);
  page.queue->push_marker(text_frame(model_marker(device_id, session, "end", tiles.size())));
}

std::shared_ptr<ClientQueue> Hub::connect(const std::string& rig_filter, const nlohmann::json& hello,
                                          Notify notify) {
  auto queue = std::make_shared<ClientQueue>();
  queue->set_live_tile_budget(config_.page_live_tile_kbit_s * 1000.0 / 8.0);
  std::lock_guard lock(mutex_);
  Page page{next_page_id_++, rig_filter, queue, std::move(notify), Clock::now(), {}};
  queue->push_control(text_frame(hello));
  queue->push_control(text_frame(rigs_message_locked()), "rigs");
  for (const auto& [device_id, rig] : rigs_) {
    if (!rig_filter.empty() && rig_filter != device_id) continue;
    if (rig.health_frame) queue->push_control(rig.health_frame, "health\n" + device_id);
    if (rig.calibration_frame) queue->push_control(rig.calibration_frame, "calibration\n" + device_id);
    if (rig.pose_frame) queue->push_control(rig.pose_frame, "pose\n" + device_id);
    for (const auto& [id, frame] : rig.anomalies)
      queue->push_control(frame, "anomaly\n" + device_id + '\n' + std::to_string(id));
    queue_model_locked(page, device_id, rig);
  }
  pages_.push_back(std::move(page));
  if (pages_.back().notify) pages_.back().notify();
  return queue;
}

void Hub::disconnect(const std::shared_ptr<ClientQueue>& queue) {
  std::lock_guard lock(mutex_);
  std::erase_if(pages_, [&](const Page& p) { return p.queue == queue; });
}

std::size_t Hub::page_count() const {
  std::lock_guard lock(mutex_);
  return pages_.size();
}

nlohmann::json Hub::rig_json_locked(const std::string& device_id, const Rig& rig,
                                    Clock::time_point now) const {
  const double silent_s = std::chrono::duration<double>(now - rig.last_heard).count();
  const bool alive = rig.has_health && rig.alive && (!config_.live || silent_s < config_.rig_silent_after_s);
  nlohmann::json j{{"device_id", device_id}, {"alive", alive}};
  if (rig.has_health) {
    const nlohmann::json h = status::to_json(rig.health);
    for (const char* k :
         {"site", "state", "software_version", "uptime_s", "cpu_percent", "rss_bytes", "disk_free_bytes"})
      j[k] = h[k];
    j["lio_status"] = protocol_word(h["lio_status"].get<std::string>());
    j["last_heard_s"] = config_.live ? nlohmann::json(silent_s) : nlohmann::json(nullptr);
    nlohmann::json sensors = nlohmann::json::array();
    for (const auto& s : h["sensors"]) {
      sensors.push_back({{"name", s["name"]},
                         {"state", protocol_word(s["state"].get<std::string>())},
                         {"detail", s["detail"]},
                         {"rate_hz", s["rate_hz"]},
                         {"received", s["received"]},
                         {"dropped", s["dropped"]},
                         {"malformed", s["malformed"]}});
    }
    j["sensors"] = std::move(sensors);
    j["queues"] = h["queues"];
  } else {
    j["state"] = "unknown";
    j["lio_status"] = "unknown";
    j["sensors"] = nlohmann::json::array();
    j["queues"] = nlohmann::json::array();
    j["last_heard_s"] = nullptr;
  }
  if (rig.last_pose) {
    const nlohmann::json& p = *rig.last_pose;
    j["last_pose"] = {{"stamp_ns", p["stamp_ns"]},
                      {"position_m", p["position_m"]},
                      {"orientation", p["orientation"]},
                      {"status", p["status"]}};
  } else {
    j["last_pose"] = nullptr;
  }
  j["model"] = {{"session_id", rig.model.session_id()},
                {"tiles", rig.model.tile_count()},
                {"voxels", rig.model.voxel_count()}};
  return j;
}

nlohmann::json Hub::rigs_message_locked() const {
  nlohmann::json rigs = nlohmann::json::array();
  const auto now = Clock::now();
  for (const auto& [device_id, rig] : rigs_) rigs.push_back(rig_json_locked(device_id, rig, now));
  return {{"type", "rigs"}, {"rigs", std::move(rigs)}};
}

nlohmann::json Hub::rigs_json() const {
  std::lock_guard lock(mutex_);
  return rigs_message_locked()["rigs"];
}

std::optional<RigAddress> Hub::rig_address(const std::string& device_id) const {
  std::lock_guard lock(mutex_);
  const auto it = rigs_.find(device_id);
  if (it == rigs_.end() || !it->second.has_health) return std::nullopt;
  return RigAddress{device_id, it->second.participant};
}

std::optional<ModelSnapshot> Hub::model(const std::string& device_id) const {
  std::lock_guard lock(mutex_);
  const auto it = rigs_.find(device_id);
  if (it == rigs_.end()) return std::nullopt;
  ModelSnapshot snapshot{device_id, it->second.model.session_id(), {}};
  for (const StoredTile* t : it->second.model.nearest_first(it->second.position_m))
    snapshot.tiles.push_back(*t);
  return snapshot;
}

nlohmann::json Hub::pages_json() const {
  std::lock_guard lock(mutex_);
  nlohmann::json pages = nlohmann::json::array();
  const auto now = Clock::now();
  for (const Page& p : pages_) {
    const ClientQueueCounters c = p.queue->counters();
    pages.push_back({{"id", p.id},
                     {"rig", p.rig},
                     {"connected_s", std::chrono::duration<double>(now - p.connected).count()},
                     {"frames_sent", c.frames_sent},
                     {"bytes_sent", c.bytes_sent},
                     {"tiles_sent", c.tiles_sent},
                     {"tiles_replaced", c.tiles_replaced},
                     {"droppable_dropped", c.droppable_dropped},
                     {"control_coalesced", c.control_coalesced},
                     {"tiles_paced", c.tiles_paced},
                     {"waiting_frames", c.waiting_frames},
                     {"waiting_bytes", c.waiting_bytes}});
  }
  return pages;
}

}  // namespace thermolio::view
