#pragma once
#include <array>
#include <memory>
#include <random>
#include <unordered_map>
#include <vector>

#include "shelf_rearrangement/collision/motion_checker.h"
#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/roadmap/nearest_neighbors.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/util/deadline.h"

namespace shelf {

// The objects standing in the scene during one motion query: exact positions (all of them) for
// the exact checks, and for the labels the occupied cells plus, as bits into the planner's
// setOffGridObjects list, the off-grid objects present. An off-grid object left out of
// `off_grid` must have its cells in `occupied` (the conservative way: every cell it overlaps).
// The exact checks see the positions alone (the StandingObjects part).
struct SceneObjects : StandingObjects {
  CellMask occupied;
  uint32_t off_grid = 0;
};

// The objects of arrangement a but `except` (-1: none), positions written to xy, as the planner
// of a plan sees them: objects on cells by their cells, objects at their starts as the off-grid
// objects of the same index (setOffGridObjects given the instance's starts).
SceneObjects objectsOf(const Scene& scene, const Instance& instance, const Arrangement& a, int except,
                       std::array<Eigen::Vector2d, kMaxObjects>& xy);

enum class MotionMode { Transit, Transfer };

// Verdicts of the fine check of each roadmap edge against what never moves -- robot vs shelf and
// itself, and the held object vs shelf and arm (0 unknown, 1 valid, 2 invalid). Edges are built
// checked at the coarser edge step; the fine check is made at first use. The verdicts hold for
// every instance, so one set serves all the plans made on a roadmap, one planner at a time.
// They stay with the roadmap's planners, not with the MotionChecker that finds them: they are
// indexed by the roadmap's edges, and the checker knows no roadmap.
struct StaticEdgeVerdicts {
  explicit StaticEdgeVerdicts(int edges)
      : robot(static_cast<std::size_t>(edges), 0), held(static_cast<std::size_t>(edges), 0) {}
  std::vector<uint8_t> robot, held;
};

struct QueryCounters {
  long queries = 0;           // query() calls
  long searches = 0;          // A* runs: up to 2 x (motion.max_lazy_repairs + 1) per query
  long collision_checks = 0;  // configurations checked exactly (by the planner's MotionChecker)
  long lazy_repairs = 0;      // edges found invalid by the exact check after a labeled search
  long search_steps = 0;      // nodes the searches expanded: A*'s, and the flood's from the goal side
  double search_seconds = 0;  // spent in the graph searches themselves (exact checks of paths excluded)
};

// Motion queries on a LabeledRoadmap with one CollisionWorld (one per thread).
//
// Labeled mode (the paper's): A* skips every edge whose label meets the occupied cells (and in
// transfer mode every edge the held object cannot pass; off-grid objects: see
// setOffGridObjects); each edge of the path found is then checked exactly against what its
// label does not answer for -- shelf and arm at the fine check step, the off-grid objects --
// and an edge that fails is excluded and A* runs again. (A label covers the edge's whole sweep,
// so an object on a cell the label leaves out cannot be touched at any step.) The non-labeled
// mode is the paper's baseline on the same roadmap: labels ignored, each edge A* expands is
// checked exactly online against every object (memoized for the query). In both, the start and
// goal join the roadmap through straight motions checked exactly against everything. Every
// exact check goes through the planner's MotionChecker; the planner keeps the search and what it
// remembers of the checks' verdicts (per edge, per join, per off-grid object), which are about
// the roadmap's edges and the plan's objects.
class RoadmapPlanner {
 public:
  // `held`: the object in hand in transfer mode. `statics`: verdicts shared with earlier planners
  // on the same roadmap (null: a fresh set).
  RoadmapPlanner(const LabeledRoadmap& roadmap, CollisionWorld& world, const RoadmapQuerySettings& query,
                 const CollisionSettings& collision, const HeldObject& held,
                 std::shared_ptr<StaticEdgeVerdicts> statics = nullptr);

  void setLabeled(bool labeled) { labeled_ = labeled; }

  // Objects standing off the grid (the starts of an instance), which the labels cannot name. As
  // in the paper, each stands for its nearest cell: A* avoids the edges whose label holds that
  // cell. An edge that touches the object all the same
  // fails the exact check of the path; the planner then finds out which off-grid objects it
  // touches and keeps these verdicts for its lifetime, so later queries avoid it at once.
  void setOffGridObjects(const std::vector<Eigen::Vector2d>& positions);
  // That verdict for edge `edge` and off-grid object k (computed on first use, for all the
  // off-grid objects together): true when the edge's motion, at the check step, keeps clear of
  // the object (with the held object in transfer mode).
  bool offGridClear(int edge, MotionMode mode, int k);
  bool labeled() const { return labeled_; }

  // A collision-free path from `from` to `to` (both included), or false. Holding: the held
  // object is attached (transfer mode).
  bool query(const JointVector& from, const JointVector& to, const SceneObjects& objects, MotionMode mode,
             const Deadline& deadline, std::vector<JointVector>& path);

  // The checker's exact checks (see MotionChecker), for callers that hold the planner.
  using Statics = MotionChecker::Statics;
  bool segmentValid(const JointVector& a, const JointVector& b, const StandingObjects& objects, bool holding,
                    Statics statics, bool a_checked = false) {
    return checker_.segmentValid(a, b, objects, holding, statics, a_checked);
  }
  bool configurationValid(const JointVector& q, const StandingObjects& objects, bool holding, Statics statics) {
    return checker_.configurationValid(q, objects, holding, statics);
  }

  // Shortcut smoothing: replaces sub-paths by straight motions that pass the exact check.
  void shortcut(std::vector<JointVector>& path, const SceneObjects& objects, bool holding, int iterations,
                std::mt19937_64& rng);

  QueryCounters counters() const {
    QueryCounters c = counters_;
    c.collision_checks = checker_.checks();
    return c;
  }
  const LabeledRoadmap& roadmap() const { return roadmap_; }
  CollisionWorld& world() { return world_; }
  // The planner's checker, shared with whoever checks motions beside it (the sampling planner),
  // so that one count covers them all.
  MotionChecker& checker() { return checker_; }

 private:
  // Nodes the configuration joins the roadmap through: straight motions to its nearest nodes,
  // as the exact check against the query's objects (sortObjects) finds them. A configuration
  // that is a roadmap node joins through itself alone unless `widen`, which adds straight
  // motions to nearby nodes. Returns whether q is a node.
  bool connect(const JointVector& q, bool holding, bool widen, std::vector<std::pair<int, double>>& out);
  // A configuration's nearest nodes and, per mode and node, what the straight motion to the node
  // touches at the check step, found on first need. The ends of queries recur -- the pre-grasps
  // of the objects at their starts, above all -- so later queries read the verdicts against
  // their own objects; a sweep along the motion is made only for cells no query asked about yet.
  struct JoinVerdict {
    uint8_t state = 0;      // 0 not swept yet, 1 clear of shelf and arm, 2 not
    CellMask known;         // cells asked about
    CellMask touched;       // of those, the cells whose standing object it touches
    uint32_t off_grid = 0;  // off-grid objects it touches (all found by the first sweep)
  };
  struct JoinSet {
    JointVector q;
    std::vector<std::pair<int, double>> near;  // node, distance
    std::vector<JoinVerdict> verdicts[2];      // transit, transfer
    int next = -1;                             // next set with the same hash
  };
  JoinSet& joinSet(const JointVector& q);
  bool joinClear(JoinSet& js, std::size_t i, bool holding);
  // A* between sources_ and sinks_, each path found checked exactly; an edge that fails is
  // excluded and A* runs again, up to motion.max_lazy_repairs times.
  bool searchLazily(const JointVector& from, const JointVector& to, const SceneObjects& objects, MotionMode mode,
                    const Deadline& deadline, std::vector<JointVector>& path);
  // A* from the sources to the sinks over the usable edges. Beside it, one node per A* step, a
  // breadth-first flood from the sinks: when the flood runs out before it meets a node A* has
  // seen, no path exists, and the search ends there. A failing query then costs the smaller of
  // the two sides (a pre-grasp boxed in by objects fails in a few steps) instead of all the
  // roadmap A* can reach; the paths found are A*'s, unchanged.
  bool astar(const std::vector<std::pair<int, double>>& sources, const std::vector<std::pair<int, double>>& sinks,
             const JointVector& goal, const SceneObjects& objects, MotionMode mode, const Deadline& deadline,
             std::vector<int>& nodes, std::vector<int>& edges);
  // A*'s heap seeded with the sources and the flood's queue with the sinks, for search search_id_;
  // returns whether the flood is to run (no source is a sink).
  bool seedSearch(const std::vector<std::pair<int, double>>& sources, const std::vector<std::pair<int, double>>& sinks,
                  const JointVector& goal);
  // One node of the flood from the sinks (queue position `next`); false when the flood has run
  // out, and so no path exists. Clears `flooding` when it meets a node A* has seen.
  bool floodStep(std::size_t& next, const SceneObjects& objects, MotionMode mode, bool& flooding);
  // The nodes and edges of the path A* found, from the parents of the goal (index nodeCount()).
  void tracePath(std::vector<int>& nodes, std::vector<int>& edges) const;
  // A*'s heuristic: the straight joint-space distance to the goal (0 at the goal itself).
  double heuristic(int v, const JointVector& goal) const {
    if (v == roadmap_.nodeCount()) return 0.0;
    return (roadmap_.node(v) - Eigen::Map<const Eigen::VectorXd>(goal.data(), goal.size())).norm();
  }
  // The heap's order: the smallest f on top.
  struct HeapOrder {
    bool operator()(const std::pair<double, int>& a, const std::pair<double, int>& b) const {
      return a.first > b.first;
    }
  };
  // Whether A* may take half-edge h (an index into targets and edge_of).
  bool edgeUsable(int half_edge, const SceneObjects& objects, MotionMode mode);
  bool anyEdgeUsable(int node, const SceneObjects& objects, MotionMode mode);
  // The exact check of a roadmap edge against the query's objects (memoized for the query).
  // Labelled: the edge's label clear of the occupied cells, the kept verdicts of the off-grid
  // objects, and an exact check against the objects neither covers (unvouched_). Non-labelled:
  // an exact check against every object.
  bool edgeExactlyValid(int edge, const SceneObjects& objects, MotionMode mode);
  // Sorts the query's objects into on_cells_, present_off_grid_ and unvouched_, and sets blocked_cells_.
  void sortObjects(const SceneObjects& objects);
  SceneObjects unvouchedObjects() const {
    return {unvouched_.data(), static_cast<int>(unvouched_.size()), CellMask(), 0};
  }
  // Adds to `touched` (bit k: off-grid object k) the off-grid objects the robot, as last posed
  // (with the held object, if any), touches.
  void addTouchedOffGrid(uint32_t& touched) const;
  // The edge is known to fail against the shelf or the arm (with the object in hand in transfer,
  // where an edge the held object cannot pass fails too): the EdgeState's copy of statics_.
  bool staticallyInvalid(int edge, MotionMode mode) const {
    return edge_state_[static_cast<std::size_t>(edge)].blocked >> (mode == MotionMode::Transfer) & 1;
  }

  const LabeledRoadmap& roadmap_;
  CollisionWorld& world_;
  RoadmapQuerySettings query_;
  MotionChecker checker_;
  bool labeled_ = true;
  QueryCounters counters_;
  ompl::NearestNeighborsGNATNoThreadSafety<int> nn_;
  JointVector probe_;  // the configuration nn_ measures against for index -1

  // Per-search scratch, sized once: stamps avoid clearing arrays between searches.
  int search_id_ = 0, query_id_ = 0;
  std::vector<double> g_;
  std::vector<int> parent_, parent_edge_, seen_, closed_, sink_of_;
  std::vector<int> flooded_, flood_queue_;  // the flood from the sinks: stamps, and its FIFO
  std::vector<double> sink_cost_;
  // What A* asks of an edge beside its label, in one record so that a test costs one cache miss
  // (a node has 81 edges on average, scattered over the edge arrays). Per mode m (bit m, index m:
  // 0 transit, 1 transfer): `blocked` -- known to fail against shelf or arm (statics_, copied
  // here when found; an edge the held object cannot pass is blocked in transfer), `swept` and
  // `touched` -- the off-grid objects the edge touches (bit k: object k), once swept.
  struct EdgeState {
    uint32_t touched[2] = {0, 0};
    int checked = 0;  // query_id_ of the last edgeExactlyValid
    uint8_t ok = 0;   // its verdict
    uint8_t blocked = 0, swept = 0;
  };
  static_assert(sizeof(EdgeState) == 16, "one record per edge, four to a cache line");
  std::vector<EdgeState> edge_state_;
  // Marks the edge blocked in the modes its static verdicts fail.
  void noteStaticVerdicts(int edge);
  std::shared_ptr<StaticEdgeVerdicts> statics_;
  // Off-grid objects: positions and nearest cells (their verdicts are in edge_state_).
  std::vector<Eigen::Vector2d> off_grid_xy_;
  std::vector<int> off_grid_cell_;
  // The query's objects sorted (sortObjects): on occupied cells, off-grid ones it names, the rest;
  // and the cells A* keeps its edges' labels clear of (the occupied ones and those the off-grid
  // objects it names stand for).
  CellMask on_cells_, blocked_cells_;
  uint32_t present_off_grid_ = 0;
  std::vector<Eigen::Vector2d> unvouched_;
  std::vector<JoinSet> joins_;                    // cleared by setOffGridObjects
  std::unordered_map<uint64_t, int> join_index_;  // hash of q -> first set in joins_
  bool fineValid(int edge, bool holding);
  std::vector<std::pair<double, int>> heap_;
  std::vector<int> near_;
  std::vector<std::pair<int, double>> sources_, sinks_;
  std::vector<int> path_nodes_, path_edges_;
};

}  // namespace shelf
