#pragma once
// A recording served like a live rig (thermolio-view --recording FILE.mcap): the file's rig topics are fed
// into the Hub at the recording's own pace, on a virtual clock the pages move with the timeline (play at a
// rate, pause, seek). A seek rebuilds every rig's model as it was at that time — the file is read again from
// the start up to it, applying tiles, poses, health, calibration and anomalies but skipping scans and
// previews, which only matter live — and sends the pages the new models. The end of the file pauses the
// clock. The messages' publish times are their `source_ns`.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "clients/view/Hub.hpp"
#include "common/mcap/McapReader.hpp"

namespace thermolio::view {

struct RecordingSourceConfig {
  double rate = 1.0;                 // playback speed at start
  bool playing = true;               // start playing (else paused at the start)
  double timeline_interval_s = 0.5;  // timeline messages while playing
};

class RecordingSource {
 public:
  // Opens the file (throws std::runtime_error naming it when it cannot be read or holds no Thermo-LIO topic
  // the viewer shows) and starts the thread. `hub` must outlive this object.
  RecordingSource(const std::filesystem::path& file, Hub& hub, RecordingSourceConfig config = {});
  ~RecordingSource();
  RecordingSource(const RecordingSource&) = delete;
  RecordingSource& operator=(const RecordingSource&) = delete;

  // {"file", "start_ns", "end_ns"}
  nlohmann::json info() const;
  // The `timeline` message.
  nlohmann::json timeline() const;
  // Thread-safe controls from the pages. A position outside the file is clamped to it (it is a timeline).
  void seek(std::int64_t position_ns);
  void play(double rate);
  void pause();
  void stop();

 private:
  enum class Apply { kAll, kState };  // kState: what a seek rebuilds (no scans, no previews)
  void loop();
  void restart_cursor();
  // Feeds the next message if its log time is at or before `until_ns`; false when it is not (or at the end).
  bool feed_next(std::int64_t until_ns, Apply apply);
  void dispatch(const mcap::MessageView& message, Apply apply);
  std::int64_t position_locked() const;

  std::filesystem::path file_;
  Hub& hub_;
  RecordingSourceConfig config_;
  std::unique_ptr<mcap::McapReader> reader_;
  std::optional<mcap::MessageCursor> cursor_;
  const mcap::MessageView* next_ = nullptr;     // read from the cursor, not fed yet
  std::map<std::uint16_t, int> channel_topic_;  // channel id -> dds::TopicId (as int) of the topics we show
  std::int64_t start_ns_ = 0, end_ns_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool playing_ = true;
  double rate_ = 1.0;
  std::int64_t anchor_position_ns_ = 0;  // position at anchor_time_
  std::chrono::steady_clock::time_point anchor_time_{};
  std::optional<std::int64_t> pending_seek_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace thermolio::view
