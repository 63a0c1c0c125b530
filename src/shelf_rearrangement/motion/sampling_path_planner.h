#pragma once
#include <memory>
#include <vector>

#include "shelf_rearrangement/collision/motion_checker.h"
#include "shelf_rearrangement/util/deadline.h"

namespace shelf {

// A sampling-based path planner for the queries the roadmap cannot answer: OMPL's RRT-Connect
// over the joint limits, every state and every motion checked exactly by a MotionChecker (shelf,
// arm, held object and the query's objects, at the check step), with no roadmap. It
// reaches into narrow passages the roadmap's samples missed; it costs far more than a roadmap
// query, so the manipulation planner asks it only where a failed move is expensive (see
// ManipulationPlanner::setThorough).
//
// Deterministic: each query's sampler is seeded from the planner's seed and the query's index,
// and a query ends after a number of samples, not after a time, so the same sequence of
// queries gives the same paths on any machine (the deadline only cuts it short).
class SamplingPathPlanner {
 public:
  SamplingPathPlanner(MotionChecker& checker, unsigned seed);
  ~SamplingPathPlanner();
  SamplingPathPlanner(const SamplingPathPlanner&) = delete;
  SamplingPathPlanner& operator=(const SamplingPathPlanner&) = delete;

  // A collision-free path from `from` to `to` (both included), found within
  // `max_samples` samples, or false (also when an end is not valid).
  bool plan(const JointVector& from, const JointVector& to, const StandingObjects& objects, bool holding,
            long max_samples, const Deadline& deadline, std::vector<JointVector>& path);

  long queries() const { return queries_; }
  long solved() const { return solved_; }

 private:
  struct Ompl;  // OMPL's types stay out of this header
  std::unique_ptr<Ompl> ompl_;
  unsigned seed_;
  long queries_ = 0, solved_ = 0;
};

}  // namespace shelf
