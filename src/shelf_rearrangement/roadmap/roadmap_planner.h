#pragma once
#include "shelf_rearrangement/roadmap/nearest_neighbors.h"

#include <random>
#include <vector>

#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/scene/deadline.h"

namespace shelf {

// The objects standing in the scene during one motion query: exact positions for the exact
// checks, occupied cells for the labels.
struct SceneObjects {
  const Eigen::Vector2d* xy = nullptr;
  int count = 0;
  CellMask occupied;
};

enum class MotionMode { Transit, Transfer };

struct QueryCounters {
  long queries = 0;           // A* searches
  long collision_checks = 0;  // configurations checked exactly
  long lazy_repairs = 0;      // edges found invalid by the exact check after a labeled search
};

// Motion queries on a LabeledRoadmap with one CollisionWorld (one per thread).
//
// Labeled mode (the paper's): A* skips every edge whose label meets the occupied cells (and in
// transfer mode every edge the held object cannot pass); the path found is then checked
// exactly against the real objects, an edge that fails is excluded and A* runs again. The
// non-labeled mode is the paper's baseline on the same roadmap: labels ignored, each edge A*
// expands is checked exactly online (memoized for the query). In both, the start and goal join
// the roadmap through exactly checked straight motions, and the final word is the exact check
// at the fine check step (objects, shelf and arm, held object).
class RoadmapPlanner {
 public:
  RoadmapPlanner(const LabeledRoadmap& roadmap, CollisionWorld& world);

  void setLabeled(bool labeled) { labeled_ = labeled; }
  bool labeled() const { return labeled_; }

  // A collision-free path from `from` to `to` (both included), or false. Holding: the standard
  // held object is attached (transfer mode).
  bool query(const JointVector& from, const JointVector& to, const SceneObjects& objects, MotionMode mode,
             const Deadline& deadline, std::vector<JointVector>& path);

  // Exact check of the straight joint motion a -> b at the check step against the objects and,
  // per `statics`, against what does not move: nothing (a motion already verified), robot vs
  // shelf and itself plus the held object vs shelf and arm, or the held object alone.
  enum class Statics { None, All, HeldOnly };
  bool segmentValid(const JointVector& a, const JointVector& b, const SceneObjects& objects, bool holding,
                    Statics statics);

  // Shortcut smoothing: replaces sub-paths by straight motions that pass the exact check.
  void shortcut(std::vector<JointVector>& path, const SceneObjects& objects, bool holding, int iterations,
                std::mt19937_64& rng);

  const QueryCounters& counters() const { return counters_; }
  const LabeledRoadmap& roadmap() const { return roadmap_; }
  CollisionWorld& world() { return world_; }

 private:
  // Nodes the configuration joins the roadmap through (straight motions checked exactly).
  void connect(const JointVector& q, const SceneObjects& objects, bool holding, std::vector<std::pair<int, double>>& out);
  bool astar(const std::vector<std::pair<int, double>>& sources, const std::vector<std::pair<int, double>>& sinks,
             const JointVector& goal, const SceneObjects& objects, MotionMode mode, const Deadline& deadline,
             std::vector<int>& nodes, std::vector<int>& edges);
  bool edgeUsable(int edge, const SceneObjects& objects, MotionMode mode);
  bool edgeExactlyValid(int edge, const SceneObjects& objects, MotionMode mode);

  const LabeledRoadmap& roadmap_;
  CollisionWorld& world_;
  HeldObject held_;
  bool labeled_ = true;
  QueryCounters counters_;
  ompl::NearestNeighborsGNATNoThreadSafety<int> nn_;
  JointVector probe_;  // the configuration nn_ measures against for index -1

  // Per-search scratch, sized once: stamps avoid clearing arrays between searches.
  int search_id_ = 0, query_id_ = 0;
  std::vector<double> g_;
  std::vector<int> parent_, parent_edge_, seen_, closed_, sink_of_;
  std::vector<double> sink_cost_;
  std::vector<int> edge_checked_, edge_ok_;
  // Edges are built checked at the edge step; at first use each is checked at the fine check
  // step against robot and shelf, and with the object in hand, and the verdict kept for good
  // (it does not depend on the objects): 0 unknown, 1 valid, 2 invalid.
  std::vector<uint8_t> robot_fine_, held_fine_;
  bool fineValid(int edge, bool holding);
  std::vector<std::pair<double, int>> heap_;
  std::vector<int> near_;
  std::vector<std::pair<int, double>> sources_, sinks_;
  std::vector<int> path_nodes_, path_edges_;
};

}  // namespace shelf
