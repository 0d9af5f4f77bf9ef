#include "clients/view/RecordingSource.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "clients/view/Frame.hpp"
#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"

namespace thermolio::view {
namespace {

using dds::TopicId;

bool shown(TopicId id) {
  switch (id) {
    case TopicId::Pose:
    case TopicId::Cloud:
    case TopicId::MapTile:
    case TopicId::ThermalImage:
    case TopicId::Health:
    case TopicId::Calibration:
    case TopicId::Anomaly:
      return true;
    default:
      return false;
  }
}

}  // namespace

RecordingSource::RecordingSource(const std::filesystem::path& file, Hub& hub, RecordingSourceConfig config)
    : file_(file), hub_(hub), config_(config), playing_(config.playing), rate_(config.rate) {
  reader_ = std::make_unique<mcap::McapReader>(file);
  std::string topics;
  for (const auto& [id, channel] : reader_->channels()) {
    const dds::TopicSpec* spec = dds::find_topic(channel.topic);
    if (spec && spec->id && shown(*spec->id) && channel.message_encoding == "cdr")
      channel_topic_[id] = static_cast<int>(*spec->id);
    topics += (topics.empty() ? "" : ", ") + channel.topic;
  }
  if (channel_topic_.empty())
    throw std::runtime_error(file.string() + ": no Thermo-LIO topic the viewer shows (topics: " +
                             (topics.empty() ? "none" : topics) + ")");
  if (!reader_->status().complete())
    spdlog::warn("{}: {}{} (playing what is readable)", file.string(), reader_->status().summary_error,
                 reader_->status().data_error.empty() ? "" : "; " + reader_->status().data_error);
  start_ns_ = static_cast<std::int64_t>(reader_->statistics().message_start_time_ns);
  end_ns_ = static_cast<std::int64_t>(reader_->statistics().message_end_time_ns);
  anchor_position_ns_ = start_ns_;
  anchor_time_ = std::chrono::steady_clock::now();
  restart_cursor();
  thread_ = std::thread([this] { loop(); });
}

RecordingSource::~RecordingSource() { stop(); }

void RecordingSource::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

nlohmann::json RecordingSource::info() const {
  return {{"file", file_.string()}, {"start_ns", start_ns_}, {"end_ns", end_ns_}};
}

std::int64_t RecordingSource::position_locked() const {
  if (!playing_) return anchor_position_ns_;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - anchor_time_).count();
  return std::min(end_ns_, anchor_position_ns_ + static_cast<std::int64_t>(elapsed_s * rate_ * 1e9));
}

nlohmann::json RecordingSource::timeline() const {
  std::lock_guard lock(mutex_);
  return {{"type", "timeline"},  {"start_ns", start_ns_},
          {"end_ns", end_ns_},   {"position_ns", position_locked()},
          {"playing", playing_}, {"rate", rate_}};
}

void RecordingSource::seek(std::int64_t position_ns) {
  {
    std::lock_guard lock(mutex_);
    pending_seek_ = std::clamp(position_ns, start_ns_, end_ns_);
  }
  wake_.notify_all();
}

void RecordingSource::play(double rate) {
  {
    std::lock_guard lock(mutex_);
    anchor_position_ns_ = position_locked();
    if (anchor_position_ns_ >= end_ns_) pending_seek_ = start_ns_;  // play at the end: from the start
    anchor_time_ = std::chrono::steady_clock::now();
    rate_ = rate;
    playing_ = true;
  }
  wake_.notify_all();
  hub_.broadcast(timeline(), "timeline");
}

void RecordingSource::pause() {
  {
    std::lock_guard lock(mutex_);
    anchor_position_ns_ = position_locked();
    anchor_time_ = std::chrono::steady_clock::now();
    playing_ = false;
  }
  wake_.notify_all();
  hub_.broadcast(timeline(), "timeline");
}

void RecordingSource::restart_cursor() {
  cursor_.reset();
  cursor_.emplace(reader_->messages());
  next_ = cursor_->next();
}

bool RecordingSource::feed_next(std::int64_t until_ns, Apply apply) {
  if (!next_ || static_cast<std::int64_t>(next_->log_time_ns) > until_ns) return false;
  dispatch(*next_, apply);
  next_ = cursor_->next();
  if (!next_ && !cursor_->error().empty()) spdlog::warn("{}: {}", file_.string(), cursor_->error());
  return true;
}

void RecordingSource::dispatch(const mcap::MessageView& m, Apply apply) {
  const auto it = channel_topic_.find(m.channel_id);
  if (it == channel_topic_.end()) return;
  const auto id = static_cast<TopicId>(it->second);
  if (apply == Apply::kState && (id == TopicId::Cloud || id == TopicId::ThermalImage)) return;
  const Stamps stamps{static_cast<std::int64_t>(m.publish_time_ns), realtime_ns()};
  const std::string what = file_.string() + " message " + std::to_string(m.sequence) + " on channel " +
                           std::to_string(m.channel_id);
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(m.data.data()),
                                            m.data.size());
  try {
    switch (id) {
      case TopicId::Pose:
        hub_.on_pose(*dds::decode_cdr<thermolio_msg_Pose>(bytes, what), stamps);
        break;
      case TopicId::Cloud:
        hub_.on_cloud(*dds::decode_cdr<thermolio_msg_Cloud>(bytes, what), stamps);
        break;
      case TopicId::MapTile:
        hub_.on_tile(*dds::decode_cdr<thermolio_msg_MapTile>(bytes, what), stamps);
        break;
      case TopicId::ThermalImage:
        hub_.on_thermal_image(*dds::decode_cdr<thermolio_msg_ThermalImage>(bytes, what), stamps);
        break;
      case TopicId::Health:
        hub_.on_health(*dds::decode_cdr<thermolio_msg_Health>(bytes, what), dds_guid_t{}, stamps);
        break;
      case TopicId::Calibration:
        hub_.on_calibration(*dds::decode_cdr<thermolio_msg_Calibration>(bytes, what));
        break;
      case TopicId::Anomaly:
        hub_.on_anomaly(*dds::decode_cdr<thermolio_msg_Anomaly>(bytes, what));
        break;
      default:
        break;
    }
  } catch (const std::exception& e) {
    // One bad message in a file loses that message, not the recording.
    spdlog::warn("{}", e.what());
  }
}

void RecordingSource::loop() {
  auto next_timeline = std::chrono::steady_clock::now();
  auto next_tick = next_timeline;
  for (;;) {
    std::optional<std::int64_t> seek_to;
    std::int64_t position = 0;
    bool playing = false;
    {
      std::unique_lock lock(mutex_);
      if (stop_) return;
      seek_to = std::exchange(pending_seek_, std::nullopt);
      if (seek_to) {
        anchor_position_ns_ = *seek_to;
        anchor_time_ = std::chrono::steady_clock::now();
      }
      position = position_locked();
      playing = playing_;
    }
    if (seek_to) {
      hub_.clear_models();
      restart_cursor();
      while (feed_next(*seek_to, Apply::kState)) {
      }
      hub_.resend_models();
      hub_.broadcast(timeline(), "timeline");
    }
    // Feed what is due, a bounded batch at a time so a seek or a stop is never far away.
    int fed = 0;
    while (fed < 256 && feed_next(position, Apply::kAll)) ++fed;
    if (playing && position >= end_ns_ && !next_) {
      pause();  // the end of the file
      continue;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_tick) {
      hub_.tick();  // the pages' `rigs` once a second, as live
      next_tick = now + std::chrono::seconds(1);
    }
    if (playing && now >= next_timeline) {
      hub_.broadcast(timeline(), "timeline");
      next_timeline = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(config_.timeline_interval_s));
    }
    if (fed == 256) continue;
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, std::chrono::milliseconds(playing ? 10 : 200),
                   [this] { return stop_ || pending_seek_.has_value(); });
  }
}

}  // namespace thermolio::view
