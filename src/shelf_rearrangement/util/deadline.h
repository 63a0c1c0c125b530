#pragma once
#include <chrono>
#include <limits>

namespace shelf {

// A time budget passed down through every layer (like OMPL's PlannerTerminationCondition):
// long loops poll expired() so a planner stops within a fraction of a second of its limit.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  static Deadline never() { return Deadline(Clock::time_point::max()); }
  static Deadline in(double seconds) {
    return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  }
  bool expired() const { return end_ != Clock::time_point::max() && Clock::now() >= end_; }
  double remaining() const {
    if (end_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(end_ - Clock::now()).count();
  }

 private:
  explicit Deadline(Clock::time_point end) : end_(end) {}
  Clock::time_point end_;
};

}  // namespace shelf
