#include "clients/view/ClientQueue.hpp"

#include <algorithm>

namespace thermolio::view {

void ClientQueue::add_waiting(const FramePtr& frame) {
  ++counters_.waiting_frames;
  counters_.waiting_bytes += frame->bytes.size();
}

void ClientQueue::remove_waiting(const FramePtr& frame) {
  --counters_.waiting_frames;
  counters_.waiting_bytes -= frame->bytes.size();
}

void ClientQueue::push_control(FramePtr frame, const std::string& coalesce_key) {
  std::lock_guard lock(mutex_);
  if (!coalesce_key.empty()) {
    if (auto it = control_by_key_.find(coalesce_key); it != control_by_key_.end()) {
      remove_waiting(it->second->frame);
      add_waiting(frame);
      it->second->frame = std::move(frame);
      ++counters_.control_coalesced;
      return;
    }
  }
  add_waiting(frame);
  control_.push_back({coalesce_key, std::move(frame)});
  if (!coalesce_key.empty()) control_by_key_[coalesce_key] = std::prev(control_.end());
}

void ClientQueue::push_tile(FramePtr frame, const std::string& tile_key, bool in_place, bool paced) {
  std::lock_guard lock(mutex_);
  if (auto it = tiles_by_key_.find(tile_key); it != tiles_by_key_.end()) {
    remove_waiting(it->second->frame);
    ++counters_.tiles_replaced;
    if (in_place) {
      add_waiting(frame);
      it->second->frame = std::move(frame);
      return;
    }
    tiles_.erase(it->second);
    tiles_by_key_.erase(it);
  }
  add_waiting(frame);
  tiles_.push_back({tile_key, std::move(frame), paced});
  tiles_by_key_[tile_key] = std::prev(tiles_.end());
}

void ClientQueue::push_marker(FramePtr frame) {
  std::lock_guard lock(mutex_);
  add_waiting(frame);
  tiles_.push_back({{}, std::move(frame)});
}

void ClientQueue::push_droppable(FramePtr frame, const std::string& stream_key, std::size_t capacity) {
  std::lock_guard lock(mutex_);
  const auto same_stream = [&](const Entry& e) { return e.key == stream_key; };
  std::size_t waiting =
      static_cast<std::size_t>(std::count_if(droppable_.begin(), droppable_.end(), same_stream));
  while (waiting >= std::max<std::size_t>(capacity, 1)) {
    const auto oldest = std::find_if(droppable_.begin(), droppable_.end(), same_stream);
    remove_waiting(oldest->frame);
    droppable_.erase(oldest);
    ++counters_.droppable_dropped;
    --waiting;
  }
  add_waiting(frame);
  droppable_.push_back({stream_key, std::move(frame)});
}

void ClientQueue::set_live_tile_budget(double bytes_per_s) {
  std::lock_guard lock(mutex_);
  budget_bytes_per_s_ = std::max(0.0, bytes_per_s);
  tokens_bytes_ = budget_bytes_per_s_;
  refilled_ = Clock::now();
}

void ClientQueue::refill(Clock::time_point now) {
  if (budget_bytes_per_s_ <= 0) return;
  const double elapsed_s = std::chrono::duration<double>(now - refilled_).count();
  if (elapsed_s > 0) {
    tokens_bytes_ = std::min(budget_bytes_per_s_, tokens_bytes_ + elapsed_s * budget_bytes_per_s_);
    refilled_ = now;
  }
}

// A paced tile goes once the budget is not in debt (it may then overdraw by its own size: tiles are sent whole).
bool ClientQueue::tile_front_ready(Clock::time_point now) {
  if (tiles_.empty()) return false;
  if (!tiles_.front().paced || budget_bytes_per_s_ <= 0) return true;
  refill(now);
  return tokens_bytes_ >= 0;
}

std::optional<ClientQueue::Clock::duration> ClientQueue::paced_wait(Clock::time_point now) const {
  std::lock_guard lock(mutex_);
  if (tiles_.empty() || !tiles_.front().paced || budget_bytes_per_s_ <= 0) return std::nullopt;
  const double elapsed_s = std::chrono::duration<double>(now - refilled_).count();
  const double missing = -(tokens_bytes_ + elapsed_s * budget_bytes_per_s_);
  if (missing <= 0) return Clock::duration::zero();
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(missing / budget_bytes_per_s_));
}

FramePtr ClientQueue::pop(Clock::time_point now) {
  std::lock_guard lock(mutex_);
  FramePtr out;
  const bool tile_ready = tile_front_ready(now);
  if (!tiles_.empty() && !tile_ready && (control_.empty() && droppable_.empty())) ++counters_.tiles_paced;
  if (!control_.empty()) {
    Entry& e = control_.front();
    if (!e.key.empty()) control_by_key_.erase(e.key);
    out = std::move(e.frame);
    control_.pop_front();
  } else if (tile_ready && (droppable_.empty() || !last_was_tile_)) {
    Entry& e = tiles_.front();
    if (e.paced && budget_bytes_per_s_ > 0) tokens_bytes_ -= double(e.frame->bytes.size());
    if (!e.key.empty()) {
      tiles_by_key_.erase(e.key);
      ++counters_.tiles_sent;
    }
    out = std::move(e.frame);
    tiles_.pop_front();
    last_was_tile_ = true;
  } else if (!droppable_.empty()) {
    out = std::move(droppable_.front().frame);
    droppable_.pop_front();
    last_was_tile_ = false;
  } else {
    return nullptr;
  }
  remove_waiting(out);
  ++counters_.frames_sent;
  counters_.bytes_sent += out->bytes.size();
  return out;
}

bool ClientQueue::empty() const {
  std::lock_guard lock(mutex_);
  return control_.empty() && tiles_.empty() && droppable_.empty();
}

ClientQueueCounters ClientQueue::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

}  // namespace thermolio::view
