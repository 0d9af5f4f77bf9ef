#include "daemon/calib/RawCapture.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "common/dds/SerializedReader.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/dds/WaitSet.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"
#include "common/util/Time.hpp"

namespace thermolio::daemon {

namespace {
constexpr dds::TopicId kRawTopics[] = {dds::TopicId::RawLidar, dds::TopicId::RawImu,
                                       dds::TopicId::RawThermal};
}  // namespace

struct RawCapture::Impl {
  dds::Participant& participant;
  std::vector<std::unique_ptr<dds::SerializedReader>> readers;
  mcap::McapWriter writer;
  recording::TopicChannels channels{writer};
  explicit Impl(dds::Participant& p) : participant(p) {}
};

const char* to_string(RawCaptureProgress::State state) {
  switch (state) {
    case RawCaptureProgress::State::Recording:
      return "recording";
    case RawCaptureProgress::State::Done:
      return "done";
    case RawCaptureProgress::State::Failed:
      return "failed";
  }
  return "invalid";
}

void RawCaptureConfig::validate() const {
  if (path.empty()) throw std::invalid_argument("capture: path must not be empty");
  if (device_id.empty()) throw std::invalid_argument("capture: device_id must not be empty");
  if (!(max_duration_s > 0) || !std::isfinite(max_duration_s)) {
    throw std::invalid_argument("capture: max_duration_s must be positive");
  }
  if (!(duration_s > 0) || !std::isfinite(duration_s) || duration_s > max_duration_s) {
    throw std::invalid_argument("duration_s must be in (0, " + std::to_string(int(max_duration_s)) + "] s");
  }
  if (max_bytes < (1u << 20)) throw std::invalid_argument("capture: max_bytes below 1 MiB");
  if (!(flush_period_s > 0) || flush_period_s > 1.0) {
    throw std::invalid_argument(
        "capture: flush_period_s must be in (0, 1] s (the MCAP writer's crash contract)");
  }
}

RawCapture::RawCapture(dds::Participant& participant, RawCaptureConfig config, DoneCallback on_done)
    : config_(std::move(config)), on_done_(std::move(on_done)), impl_(std::make_unique<Impl>(participant)) {
  config_.validate();
  std::error_code ec;
  if (config_.path.has_parent_path()) std::filesystem::create_directories(config_.path.parent_path(), ec);
  if (ec)
    throw std::runtime_error("cannot create " + config_.path.parent_path().string() + ": " + ec.message());
  for (const dds::TopicId id : kRawTopics) {
    // Keep every sample until this thread takes it: the raw topics are lossless streams.
    impl_->readers.push_back(std::make_unique<dds::SerializedReader>(participant, dds::topic_spec(id), 0));
  }
  impl_->writer.open(config_.path);  // throws McapError naming the file
  thread_ = std::thread([this] { run(); });
}

RawCapture::~RawCapture() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

void RawCapture::cancel() { cancel_ = true; }

RawCaptureProgress RawCapture::progress() const {
  std::lock_guard lock(mutex_);
  return progress_;
}

void RawCapture::run() {
  std::optional<dds::WaitSet> waitset;
  waitset.emplace(impl_->participant);
  for (size_t i = 0; i < impl_->readers.size(); ++i)
    waitset->attach(impl_->readers[i]->read_condition(), dds_attach_t(i));
  const int64_t start_ns = util::monotonic_ns();
  const int64_t end_ns = start_ns + static_cast<int64_t>(config_.duration_s * 1e9);
  const int64_t flush_ns = static_cast<int64_t>(config_.flush_period_s * 1e9);
  int64_t next_flush = start_ns + flush_ns;
  std::string error;
  try {
    while (!cancel_) {
      const int64_t now = util::monotonic_ns();
      if (now >= end_ns) break;
      waitset->wait(
          std::chrono::nanoseconds(std::clamp<int64_t>(std::min(next_flush, end_ns) - now, 0, 100'000'000)));
      uint64_t counts[3] = {0, 0, 0};
      int64_t first = 0, last = 0;
      for (size_t i = 0; i < impl_->readers.size(); ++i) {
        dds::SerializedReader& reader = *impl_->readers[i];
        reader.take(
            [&](const dds::SerializedSample& s) {
              std::string_view device;
              try {
                device = dds::device_id_from_cdr(s.cdr);
              } catch (const std::invalid_argument&) {
                return;  // not a sample of ours; the recorder counts these, a capture only keeps its own
              }
              if (device != config_.device_id) return;
              impl_->channels.write(reader.spec(), config_.device_id, util::now_ns(), s.meta.source_time_ns,
                                    s.cdr);
              ++counts[i];
              if (first == 0 || s.meta.source_time_ns < first) first = s.meta.source_time_ns;
              last = std::max(last, s.meta.source_time_ns);
            },
            256);
      }
      const int64_t after = util::monotonic_ns();
      if (after >= next_flush) {
        impl_->writer.flush();
        next_flush = after + flush_ns;
      }
      const uint64_t bytes = impl_->writer.bytes_written() + impl_->writer.pending_bytes();
      {
        std::lock_guard lock(mutex_);
        progress_.lidar_packets += counts[0];
        progress_.imu_samples += counts[1];
        progress_.thermal_frames += counts[2];
        if (first != 0 && (progress_.first_stamp_ns == 0 || first < progress_.first_stamp_ns)) {
          progress_.first_stamp_ns = first;
        }
        progress_.last_stamp_ns = std::max(progress_.last_stamp_ns, last);
        progress_.elapsed_s = double(after - start_ns) * 1e-9;
        progress_.bytes = bytes;
      }
      if (bytes >= config_.max_bytes) {
        error = "stopped early at " + std::to_string(bytes) + " bytes (the capture's size limit)";
        break;
      }
    }
    if (cancel_ && error.empty()) error = "cancelled";
    impl_->writer.close();
  } catch (const std::exception& e) {
    // Disk full or an I/O error: the file keeps what was flushed and is closed as far as possible.
    error = e.what();
    try {
      impl_->writer.close();
    } catch (const std::exception&) {
    }
  }
  RawCaptureProgress done;
  {
    std::lock_guard lock(mutex_);
    progress_.elapsed_s = double(util::monotonic_ns() - start_ns) * 1e-9;
    progress_.bytes = impl_->writer.bytes_written();
    progress_.error = error;
    progress_.state = error.empty() ? RawCaptureProgress::State::Done : RawCaptureProgress::State::Failed;
    done = progress_;
  }
  // The readers keep every sample: gone with the capture, so nothing piles up while the status is kept.
  waitset.reset();
  impl_->readers.clear();
  spdlog::info(
      "calibration capture {}: {} lidar packets, {} IMU samples, {} thermal frames in {:.1f} s, {} bytes{}",
      config_.path.string(), done.lidar_packets, done.imu_samples, done.thermal_frames, done.elapsed_s,
      done.bytes, error.empty() ? "" : " (" + error + ")");
  if (on_done_) {
    try {
      on_done_(done);
    } catch (const std::exception& e) {
      spdlog::error("calibration capture: {}", e.what());
    }
  }
  finished_ = true;
}

}  // namespace thermolio::daemon
