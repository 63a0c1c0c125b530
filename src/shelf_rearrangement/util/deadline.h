#pragma once
#include <atomic>
#include <chrono>
#include <limits>

namespace shelf {

// A time budget passed down through every layer (like OMPL's PlannerTerminationCondition):
// long loops poll expired() so a planner stops within a fraction of a second of its limit. It
// may also watch a cancel flag set by another thread (a cancelled action goal): the same polls
// then stop the search as soon as the flag is raised.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  static Deadline never() { return Deadline(Clock::time_point::max()); }
  static Deadline in(double seconds) {
    return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  }
  // This deadline, expired also once `*flag` is true (null: no flag). The flag must outlive it.
  Deadline cancelledBy(const std::atomic<bool>* flag) const {
    Deadline d = *this;
    d.cancel_ = flag;
    return d;
  }
  bool cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
  bool expired() const { return cancelled() || (end_ != Clock::time_point::max() && Clock::now() >= end_); }
  double remaining() const {
    if (cancelled()) return 0.0;
    if (end_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(end_ - Clock::now()).count();
  }

 private:
  explicit Deadline(Clock::time_point end) : end_(end) {}
  Clock::time_point end_;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace shelf
