#pragma once
#include <array>
#include <random>
#include <vector>

#include "shelf_rearrangement/motion/motion_settings.h"
#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/motion/sampling_path_planner.h"
#include "shelf_rearrangement/roadmap/roadmap_planner.h"

namespace shelf {

// One pick-and-place on the labeled roadmap (the MoveOracle the rearrangement search uses):
// for each grasp of the object where it stands, transit to its pre-grasp, the approach over the
// object and down to it, the lift with the object in hand and the way back out, the transfer to
// a pre-grasp at the target, the way in over the cell, the lowering, and the retreat up and out
// without it (Grasp: the three configurations of a grasp). Every segment is checked exactly
// against the objects at their true positions; the roadmap paths of a finished plan are
// shortcut by smooth(). Thorough moves (setThorough) ask the sampling planner for the transit
// and transfer paths the roadmap has not got, a few per move (MotionSettings::sampling_*). A
// move never leaves the robot where the roadmap does not lead home (see move()), so whether a
// move succeeds does not depend on the moves before it.
class ManipulationPlanner : public MoveOracle {
 public:
  // `statics`: fine-check verdicts of the roadmap's edges kept from earlier plans (null: none).
  ManipulationPlanner(const LabeledRoadmap& roadmap, CollisionWorld& world, const ManipulationSettings& settings,
                      const Instance& instance, unsigned seed, std::shared_ptr<StaticEdgeVerdicts> statics = nullptr);

  void setLabeled(bool labeled) { roadmap_planner_.setLabeled(labeled); }
  void setThorough(bool thorough) override { thorough_ = thorough; }

  std::vector<CellMask> graspCells(int object, int16_t where) override;
  std::vector<uint32_t> graspStartBlockers(int object, int16_t where) override;
  bool move(const Arrangement& before, int object, int16_t target, const JointVector& q_start, const Deadline& deadline,
            Motion& out, std::string* why = nullptr) override;
  JointVector home() const override { return roadmap_.nodeConfig(roadmap_.home_node); }
  // Shortcuts the roadmap paths of a finished plan (transit, and transfer from its pre-grasp on)
  // among the objects as they stand at each move; the moves' ends stay where they are. Done
  // once on the plan returned, not on every move the search tries. Stops at `deadline`: the
  // plan is valid at every stage, shortcut or not.
  void smooth(Solution& s, const Arrangement& start, const Deadline& deadline);
  const MotionStats& stats() const override;

  // Grasps of `object` standing at `where` (its start: generated on first use, and kept unless
  // `deadline` cut the generation short; a cell: the roadmap's).
  const PositionGrasps& graspsAt(int object, int16_t where, const Deadline& deadline = Deadline::never());

 private:
  // The objects around one move, as the roadmap planner sees them (positions point into the
  // struct itself, hence no copies).
  struct MoveScene {
    MoveScene(const Scene& scene, const Instance& instance, const Arrangement& before, int object, int16_t target);
    MoveScene(const MoveScene&) = delete;
    MoveScene& operator=(const MoveScene&) = delete;
    int object;
    int16_t from, to;                                           // where the object stands, its target
    std::array<Eigen::Vector2d, kMaxObjects + 1> xy, xy_after;  // the others, then the object / the target
    CellMask occupied;                                          // cells of the others standing on cells
    SceneObjects with_self, without_self, after;                // before the pick, in hand, after the place
  };
  bool exact(const JointVector& a, const JointVector& b, const SceneObjects& objects, bool holding);
  // Both straight motions between g's pre-grasp and its grasp (through q_lifted), either way.
  bool graspWayClear(const Grasp& g, const SceneObjects& objects, bool holding);
  // A transit path q -> to; when there is none, one through home (the path q -> home is kept
  // for the next call from the same q and arrangement: the solvers try several moves from a node).
  bool transit(const Arrangement& before, const JointVector& q, const JointVector& to, const SceneObjects& objects,
               const Deadline& deadline, std::vector<JointVector>& path);
  // The place grasps at the target clear of the objects, by their labels and the exact check of
  // their straight motions (which sees the off-grid objects too).
  std::vector<int> clearPlaceGrasps(const PositionGrasps& places, const MoveScene& ms);
  // The second half of a move whose pick grasp g is reached (by transit_path_): the place grasps
  // of place_order, nearest pre-grasp first, until one has a transfer path and a way out after.
  enum class PlaceOutcome { Placed, NotPlaced, TimeLimit };
  PlaceOutcome placeFrom(const Grasp& g, const PositionGrasps& places, std::vector<int> place_order,
                         const MoveScene& ms, const Deadline& deadline, Motion& out, const char*& stage);
  // The retreat from place grasp p, empty-handed: up and back to its pre-grasp, and further
  // back along transfer_path_ until the roadmap leads home from there. The robot must not be
  // left where it cannot get home from -- right in front of the object just placed, the
  // roadmap's edges may all be blocked -- or later moves would depend on the order of the ones
  // before them. False when no such point is found.
  bool wayOut(const Grasp& p, const MoveScene& ms, const Deadline& deadline, std::vector<JointVector>& retreat);
  // In a thorough move, while its allowance lasts: the sampling planner's path from -> to.
  bool sampledPath(const JointVector& from, const JointVector& to, const SceneObjects& objects, bool holding,
                   const Deadline& deadline, std::vector<JointVector>& path);

  const LabeledRoadmap& roadmap_;
  CollisionWorld& world_;
  MotionSettings motion_;
  const Instance& instance_;
  unsigned seed_;
  RoadmapPlanner roadmap_planner_;
  SamplingPathPlanner sampling_planner_;
  bool thorough_ = false;
  int sampling_left_ = 0;  // sampling queries the move in progress may still make
  GraspGenerator grasp_generator_;
  std::vector<PositionGrasps> start_grasps_;
  std::vector<uint8_t> start_grasps_ready_;
  // Per cell, once asked: graspStartBlockers for every object at its start (a cell's grasps are
  // the same whichever object stands there; the mover's own bit is cleared on return).
  std::vector<std::vector<uint32_t>> cell_start_blockers_;
  std::mt19937_64 rng_;
  mutable MotionStats stats_;
  std::vector<JointVector> transit_path_, transfer_path_;
  std::vector<JointVector> escape_path_;  // scratch: the way home checked after placing
  struct HomeWay {                        // the last q -> home transit planned
    Arrangement before;
    JointVector q;
    bool found = false;
    std::vector<JointVector> path;
  } home_way_;
};

}  // namespace shelf
