#pragma once
#include <random>
#include <vector>

#include "shelf_rearrangement/collision/motion_checker.h"
#include "shelf_rearrangement/grasps/grasp_settings.h"
#include "shelf_rearrangement/util/deadline.h"

namespace shelf {

// One side grasp of an object standing at a position: three configurations and the grid cells
// the arm touches at and between them. The empty hand comes in at the lifted height, from the
// pre-grasp over the object to `q_lifted`, and goes down to `q_grasp`; with the object it goes
// back up to `q_lifted` and out to the pre-grasp (placing is the same in reverse). The cells,
// mapped to the objects whose goals are there, are the colliding-object sets C_i^k that CIRS
// reasons with.
struct Grasp {
  double yaw = 0.0;         // approach direction from +x, radians
  JointVector q_grasp;      // the tool on the object's grasp point
  JointVector q_lifted;     // the same, lift_height higher
  JointVector q_pregrasp;   // at the lifted height, pregrasp_distance back along the approach
  CellMask grasp_cells;     // touched by the arm at q_grasp (own footprint excluded)
  CellMask pregrasp_cells;  // touched by the arm at q_pregrasp
  CellMask approach_cells;  // touched anywhere on the approach pre-grasp -> lifted -> grasp
  CellMask holding_cells;   // touched by the held object on that way (for placing)
  CellMask allCells() const { return grasp_cells | pregrasp_cells | approach_cells; }
};

// The grasps of one position (a grid cell or an off-grid start).
struct PositionGrasps {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  int cell = -1;       // grid cell, or -1 off the grid
  CellMask footprint;  // cells this position's object overlaps (never counted as colliding)
  std::vector<Grasp> grasps;
  // Why no grasp survived, for the coverage report: "reach", "wall", "ceiling", ... (empty if any).
  std::string failure;
};

// Makes grasps by the grasp rule: for each approach yaw, IK for the grasp pose, then for the
// lifted pose and the pre-grasp, each seeded from the one before; all valid against the shelf,
// the two straight motions between them valid with and without the object in hand (checked as
// `collision` says; the held object may rest on the surface on the way down to the grasp). The
// full search makes world.kinematics().settings().restarts random attempts after the first.
class GraspGenerator {
 public:
  GraspGenerator(CollisionWorld& world, const GraspSettings& grasp, const CollisionSettings& collision)
      : world_(world), grasp_(grasp), checker_(world, collision, standardHeldObject(world.scene(), grasp)) {}

  // Deterministic for a given (position, seed).
  PositionGrasps generate(const Eigen::Vector2d& xy, unsigned seed);
  // The same for an off-grid position, faster: IK starts from the postures of the grasps at the
  // grid cells around xy (`cells`: the grasps of every cell, index = cell), with no random
  // restarts; a yaw none of those cells has gets one attempt. Where that finds no grasp at all,
  // the full search decides. test_grasps compares it with the full search at start positions.
  // Once `deadline` has expired no IK attempt starts: the grasps found so far are returned.
  PositionGrasps generateAmong(const Eigen::Vector2d& xy, unsigned seed, const std::vector<PositionGrasps>& cells,
                               const Deadline& deadline = Deadline::never());
  // Grasps of every grid cell, index = cell.
  std::vector<PositionGrasps> forAllCells(unsigned seed);
  // The tool pose of a grasp (graspToolPose): `back` along the approach, `up` above the grasp.
  Eigen::Isometry3d toolTarget(const Eigen::Vector2d& xy, double yaw, double back, double up = 0.0) const;

  // Number of IK solves and the time of each, for the coverage report.
  long ikCalls() const { return ik_calls_; }
  const std::vector<double>& ikMillis() const { return ik_millis_; }

 private:
  // `around`: the cells whose grasps seed IK (null: the last success and random seeds).
  PositionGrasps generateSeeded(const Eigen::Vector2d& xy, unsigned seed,
                                const std::vector<const PositionGrasps*>* around, const Deadline& deadline);
  bool solveIk(const Eigen::Isometry3d& target, const JointVector& seed, std::mt19937_64& rng, int restarts,
               JointVector& out);
  // Cells the arm (and the held object when holding) touches along from -> to at the check
  // step; false when the robot or held object hits the shelf on the way (`statics`: All, or
  // AllOnSupport where the held object rests on the surface).
  bool sweep(const JointVector& from, const JointVector& to, bool holding, MotionChecker::Statics statics,
             CellMask& arm, CellMask& held_cells);
  // The three configurations of g at xy, IK seeded from seed_q; false when one has no solution.
  bool solveGrasp(const Eigen::Vector2d& xy, const JointVector& seed_q, std::mt19937_64& rng, Grasp& g);
  // The sweeps of the grasp's motions and its cells; false when the shelf is in the way.
  bool labelGrasp(const PositionGrasps& at, Grasp& g);

  CollisionWorld& world_;
  GraspSettings grasp_;
  MotionChecker checker_;  // over world_, holding the object as this grasp rule does
  long ik_calls_ = 0;
  std::vector<double> ik_millis_;
};

}  // namespace shelf
