#pragma once
#include "shelf_rearrangement/collision/collision_settings.h"
#include "shelf_rearrangement/collision/collision_world.h"
#include "shelf_rearrangement/collision/held_object.h"

namespace shelf {

// The upright objects standing in the scene during a check: their axes' positions.
struct StandingObjects {
  const Eigen::Vector2d* xy = nullptr;
  int count = 0;
};

// Calls visit(i) for the waypoints i = 1..n of a straight motion cut into n segments (and i = 0
// too when `with_start`), coarse to fine: n, then the odd multiples of each power of 2 from the
// largest below n down (every i in 1..n is the odd multiple of exactly one). Stops, returning
// false, at the first visit that does. A motion that fails usually fails over a stretch, which
// the coarse passes hit early, and most motions tried (shortcuts, joins, edges) fail.
template <class Visit>
bool coarseToFine(int n, bool with_start, Visit&& visit) {
  if (!visit(n)) return false;
  int stride = 1;
  while (stride * 2 <= n) stride *= 2;
  for (; stride >= 1; stride /= 2)
    for (int i = stride; i < n; i += 2 * stride)
      if (!visit(i)) return false;
  return !with_start || visit(0);
}

// The exact check of straight joint-space motions over one CollisionWorld (as OMPL keeps its
// StateValidityChecker and MotionValidator apart from its planners): is the motion a -> b valid
// at the check step, with these objects standing, and with the held object in hand or not? The
// roadmap queries, the sampling planner and the grasps check through it, so all of them visit
// the same waypoints, keep the same clearance and count the same way.
//
// It keeps no verdicts: what is worth remembering depends on what the caller asks about (roadmap
// edges, joins to the roadmap, grasps) and stays with the caller. One per CollisionWorld, on its
// thread; a check allocates nothing (joint vectors have a fixed capacity).
class MotionChecker {
 public:
  MotionChecker(CollisionWorld& world, const CollisionSettings& collision, const HeldObject& held)
      : world_(world), collision_(collision), held_(held) {}
  MotionChecker(const MotionChecker&) = delete;
  MotionChecker& operator=(const MotionChecker&) = delete;

  // What a check covers beside the objects: nothing (a motion already verified against what
  // does not move), robot vs shelf and itself plus the held object vs shelf and arm (and its
  // tilt), the held object alone, or All for a lift or lowering at a grasp, where the held object
  // may rest on the surface under it (CollisionWorld::heldValid's on_support).
  enum class Statics { None, All, HeldOnly, AllOnSupport };

  // Exact check of the straight joint motion a -> b at the check step (waypoints coarse to
  // fine). `a_checked`: a itself has passed this check already and is not checked again.
  bool segmentValid(const JointVector& a, const JointVector& b, const StandingObjects& objects, bool holding,
                    Statics statics, bool a_checked = false);
  // The same check of one configuration.
  bool configurationValid(const JointVector& q, const StandingObjects& objects, bool holding, Statics statics);

  // For callers that ask more of a motion than a verdict (which cells or objects it touches):
  // poses the robot (with the held object when holding) at waypoint i of n of a -> b, counted as
  // a check; the questions then go to world().
  void poseAt(const JointVector& a, const JointVector& b, int i, int n, bool holding);
  // The number of segments of a -> b at the check step (waypoints 0..n).
  int segments(const JointVector& a, const JointVector& b) const;

  // Configurations posed for a check so far.
  long checks() const { return checks_; }
  const CollisionSettings& settings() const { return collision_; }
  const HeldObject& held() const { return held_; }
  CollisionWorld& world() { return world_; }
  const CollisionWorld& world() const { return world_; }

 private:
  CollisionWorld& world_;
  CollisionSettings collision_;
  HeldObject held_;
  long checks_ = 0;
};

}  // namespace shelf
