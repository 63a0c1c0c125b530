#pragma once
#include <string>
#include <vector>

#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/util/deadline.h"

namespace shelf {

// A piecewise-linear joint path. Consecutive waypoints are joined by straight joint-space
// motion, checked at the scene's label step with interpolationSegments().
struct TrajectorySegment {
  // A move's segments in order: transit, approach (empty-handed, down to the grasp), lift (the
  // object straight up), transfer, place (to above the target), lower (straight down), retreat.
  enum class Kind { Transit, Approach, Lift, Transfer, Place, Lower, Retreat };
  static constexpr Kind kKinds[] = {Kind::Transit, Kind::Approach, Kind::Lift,   Kind::Transfer,
                                    Kind::Place,   Kind::Lower,    Kind::Retreat};
  Kind kind = Kind::Transit;
  bool holding = false;  // the moved object is in the gripper (standardHeldObject)
  std::vector<JointVector> waypoints;
};
const char* kindName(TrajectorySegment::Kind k);

// One pick-and-place: the object moved from where it stood (arrangement `before`) to a cell.
struct Motion {
  int object = -1;
  int16_t from = Arrangement::kAtStart;     // as in Arrangement::where
  int16_t to = -1;                          // target cell
  std::vector<TrajectorySegment> segments;  // in the order of TrajectorySegment::Kind
  JointVector start() const { return segments.front().waypoints.front(); }
  JointVector end() const { return segments.back().waypoints.back(); }
};

// A whole plan: the moves in order, each starting where the last ended.
struct Solution {
  std::vector<Motion> motions;
  int buffers(int objects) const { return static_cast<int>(motions.size()) - objects; }
};

struct MotionStats {
  long motion_queries = 0;    // A* queries on the roadmap
  long collision_checks = 0;  // exact configuration checks
  long moves_planned = 0;     // move() calls
  long moves_failed = 0;
  long sampling_queries = 0;  // queries the roadmap failed, asked of the sampling planner (thorough moves)
  long sampling_solved = 0;   // of those, the ones it found a path for
};

// What the rearrangement search asks of the motion layer. The real implementation plans on the
// labeled roadmap; tests of the search may use a synthetic one.
class MoveOracle {
 public:
  virtual ~MoveOracle() = default;
  // For object `object` standing at `where` (a cell, or Arrangement::kAtStart): the cells that
  // each of its usable grasps touches (one mask per grasp; grasp, pre-grasp and approach). No
  // grasp at all gives an empty vector.
  virtual std::vector<CellMask> graspCells(int object, int16_t where) = 0;
  // For the same grasps, in the same order: the objects (bit k: object k) whose presence at
  // their start positions alone makes the grasp unusable. A set only when certain (checked
  // exactly), so a lower bound built on it stays a lower bound.
  virtual std::vector<uint32_t> graspStartBlockers(int object, int16_t where) = 0;
  // Plans moving `object` from its place in `before` to cell `target`, the robot starting at
  // `q_start`. Fills `out` and returns true, or returns false (unreachable, blocked, or out of
  // time) with the failing stage in `why` when given.
  virtual bool move(const Arrangement& before, int object, int16_t target, const JointVector& q_start,
                    const Deadline& deadline, Motion& out, std::string* why = nullptr) = 0;
  virtual JointVector home() const = 0;
  virtual const MotionStats& stats() const = 0;
  // Thorough moves try harder where the motion layer's fast method finds no path, at a far
  // higher cost per failure: for the moves whose failure costs the search more than that.
  virtual void setThorough(bool thorough) {}
};

}  // namespace shelf
