#pragma once
// A request to end long work early: an interrupt flag (a signal handler sets it) or a
// deadline (max_seconds). The search hands one to every IK call; solvers poll it in their
// loops and return what they have, and the search then ends with its status.

#include <atomic>
#include <chrono>

namespace reachgrasp {

class StopToken {
 public:
  using Clock = std::chrono::steady_clock;

  StopToken() = default;  // never stops
  StopToken(const std::atomic<bool>* interrupt, Clock::time_point deadline) : interrupt_(interrupt), deadline_(deadline) {}

  // Cheap enough to ask every solver iteration (a relaxed load and a clock read).
  bool stop_requested() const {
    return (interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed)) || Clock::now() >= deadline_;
  }
  // The interrupt flag it watches (null: none).
  const std::atomic<bool>* interrupt() const { return interrupt_; }

 private:
  const std::atomic<bool>* interrupt_ = nullptr;
  Clock::time_point deadline_ = Clock::time_point::max();
};

}  // namespace reachgrasp
