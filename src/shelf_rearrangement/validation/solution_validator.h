#pragma once
#include <limits>
#include <memory>
#include <string>

#include "shelf_rearrangement/grasps/grasp_settings.h"
#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/util/deadline.h"
#include "shelf_rearrangement/validation/validator_settings.h"

namespace shelf {

// The verdict on a plan; on failure, where the first failure is (indices into
// Solution::motions, Motion::segments and TrajectorySegment::waypoints; -1 when not applicable).
// For a failure between two waypoints, `waypoint` is the piece's first waypoint.
struct ValidationReport {
  bool valid = true;
  std::string message;
  int motion = -1;
  int segment = -1;
  int waypoint = -1;
  // The held object over the states replayed: its largest tilt from upright (rad), and the
  // smallest height of its lowest point above the surface between each lift and lowering, where
  // it is over the shelf's support (m; infinity when nothing was carried there).
  double max_held_tilt = 0.0;
  double min_held_clearance = std::numeric_limits<double>::infinity();
};

// Replays a plan against a collision check of its own, independent of CollisionWorld (the
// ReplayWorld): Bullet shapes for the robot's link primitives (posed by KDL forward kinematics),
// the shelf boxes, every object at its true position in the arrangement before each motion, the moved one
// too (standing where it stood up to its grasp, attached to the tool in `holding` segments,
// standing at its target cell from its release on; no link pair is exempt from it), with no
// margin: only real penetration (distance < 0) is a collision; touching within 1e-9 m is clear.
// The held object is the whole cylinder. The one pair exempt is the held object and the shelf
// box under it (the support) at the grasp and release configurations, where it stands on it.
// Holding starts with a lift and ends with a lowering: straight up or down over the grasp point
// (the tool within 2 mm of the vertical through it, between the grasp height and lift_height
// above it at every state), the lift ending and the lowering starting lift_height up. At every
// holding state the object is upright within ValidatorSettings::max_held_tilt.
// Narrow phase: a decision on every checked pair whose bounding boxes overlap (Bullet's
// broadphase boxes, widened by its contact threshold). Against an object (an upright cylinder) it is exact and
// Bullet-free (Bullet's GJK/EPA missed real box-cylinder penetrations): a link box is cut to the objects' height slab
// (its faces clipped by Sutherland-Hodgman), and penetrates when the cylinder's axis lies
// strictly within the radius of the cut's planar shadow; an upright held cylinder (axis vertical
// within 1e-9) is two circles with overlapping height ranges. Elsewhere Bullet's GJK/EPA
// penetration query (btGjkEpaSolver2, several initial directions) decides: against the shelf
// and the robot itself it matches an exact separating-axis oracle to 0.01 mm (tests); it also
// decides the held cylinder against shelf and links, and a tilted held cylinder against objects.
// Link pairs are skipped as CollisionWorld skips them (one rigid body, one moving joint apart,
// RobotModel::disabledCollisionPairs), the held object against links rigid with the tool.
// Also checks joint limits at every
// waypoint, continuity (the first motion starts at the robot's home, every motion where the last
// ended, every segment where the last ended), that each object is grasped where it stands and
// released at its target cell (by the grasp rule), and that the final arrangement is the
// instance's goal. Every straight piece is replayed at validator.step with interpolationSegments().
// The validator's collision check of single configurations, for tests and diagnostics: `objects`
// cylinder slots (all absent until set), the held object attached when holding.
class ReplayWorld;
class IndependentCollisionCheck {
 public:
  IndependentCollisionCheck(const Scene& scene, const GraspSettings& grasp, std::shared_ptr<const RobotModel> robot,
                            int objects);
  ~IndependentCollisionCheck();
  void setObject(int index, const Eigen::Vector2d& xy, bool present = true);
  void setHolding(bool holding);
  // The grasp or release state: the held object stands on the support (that pair not checked).
  void setHeldOnSupport(bool on_support);
  // Empty when q is free of penetration, otherwise which shapes penetrate and by how much.
  std::string collision(const JointVector& q);

 private:
  std::unique_ptr<ReplayWorld> world_;
};

// `stop` (a cancel, never a time limit: a plan is validated whole) is polled before each
// segment; once it has expired the report is invalid, "stopped before the end". The motions are
// replayed on validator.threads threads, each from where the motions before it leave objects
// and robot; the report is the one a replay in order gives.
ValidationReport validateSolution(const Scene& scene, const GraspSettings& grasp, const ValidatorSettings& validator,
                                  std::shared_ptr<const RobotModel> robot, const Instance& instance,
                                  const Solution& solution, const Deadline& stop = Deadline::never());

}  // namespace shelf
