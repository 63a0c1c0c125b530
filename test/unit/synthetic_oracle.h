#pragma once
// A synthetic MoveOracle for testing the rearrangement search without a robot: abstract objects
// with off-grid starts and goal cells, and grasps that are blocked by objects standing on given
// cells (reported by graspCells, so the labels are exact for objects on cells) or by given
// objects while these still stand at their starts (not reported: starts are off the grid).
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf::test {

struct SyntheticGrasp {
  CellMask cells;               // blocked while any other object stands on one of these cells
  uint32_t start_blockers = 0;  // blocked while any of these objects is still at its start
};

struct SyntheticParams {
  int min_grasps = 1, max_grasps = 3;
  double p_goal_cell = 0.15;   // a grasp touches the goal cell of another object
  double p_other_cell = 0.03;  // a grasp touches a non-goal cell (a possible buffer)
  double p_start_blocker = 0.08;
};

class SyntheticOracle : public MoveOracle {
 public:
  // Random grasps (generated lazily and deterministically from the seed) for every
  // (object, where) not set explicitly. With random = false, unset grasps are a single
  // never-blocked grasp.
  SyntheticOracle(std::vector<int> goal_cells, int grid_cells, unsigned seed, bool random = true,
                  SyntheticParams params = {})
      : goals_(std::move(goal_cells)), grid_cells_(grid_cells), seed_(seed), random_(random), params_(params) {}

  void setGrasps(int object, int16_t where, std::vector<SyntheticGrasp> grasps) {
    grasps_[{object, where}] = std::move(grasps);
  }
  // A blockage no grasp reports (as a path blocked in the shelf would be): moving `object` to
  // `target` fails while `blocker` stands at `blocker_where`.
  // With thorough_clears, only the quick moves fail (as a path the roadmap lacks and the sampling
  // planner of the thorough moves finds).
  void addHiddenBlock(int object, int16_t target, int blocker, int16_t blocker_where, bool thorough_clears = false) {
    hidden_.push_back({object, target, blocker, blocker_where, thorough_clears});
  }
  void setThorough(bool thorough) override { thorough_ = thorough; }
  int size() const { return static_cast<int>(goals_.size()); }

  std::vector<CellMask> graspCells(int object, int16_t where) override {
    std::vector<CellMask> out;
    for (const SyntheticGrasp& g : grasps(object, where)) out.push_back(g.cells);
    return out;
  }

  std::vector<uint32_t> graspStartBlockers(int object, int16_t where) override {
    std::vector<uint32_t> out;
    for (const SyntheticGrasp& g : grasps(object, where)) out.push_back(g.start_blockers);
    return out;
  }

  // The ground truth of a move (no counting): pick at the object's place, place at target.
  bool feasible(const Arrangement& before, int object, int16_t target) {
    CellMask occupied;
    uint32_t at_start = 0;
    for (const HiddenBlock& h : hidden_)
      if (h.object == object && h.target == target && before.where[h.blocker] == h.blocker_where &&
          !(thorough_ && h.thorough_clears))
        return false;
    for (int k = 0; k < before.count; ++k) {
      if (k == object || before.where[k] == Arrangement::kAbsent) continue;
      if (before.where[k] == Arrangement::kAtStart)
        at_start |= 1u << k;
      else
        occupied.set(static_cast<std::size_t>(before.where[k]));
    }
    if (target < 0 || occupied.test(static_cast<std::size_t>(target))) return false;
    auto usable = [&](const std::vector<SyntheticGrasp>& gs) {
      for (const SyntheticGrasp& g : gs)
        if (!(g.cells & occupied).any() && !(g.start_blockers & at_start)) return true;
      return false;
    };
    return usable(grasps(object, before.where[object])) && usable(grasps(object, target));
  }

  bool move(const Arrangement& before, int object, int16_t target, const JointVector& q_start, const Deadline& deadline,
            Motion& out, std::string* why = nullptr) override {
    ++stats_.moves_planned;
    if (deadline.expired()) {
      ++stats_.moves_failed;
      if (why) *why = "deadline";
      return false;
    }
    if (!feasible(before, object, target)) {
      ++stats_.moves_failed;
      if (why) *why = "blocked";
      return false;
    }
    stats_.motion_queries += 2;
    out = Motion{};
    out.object = object;
    out.from = before.where[object];
    out.to = target;
    TrajectorySegment seg;
    seg.kind = TrajectorySegment::Kind::Transfer;
    seg.holding = true;
    seg.waypoints.push_back(q_start);
    seg.waypoints.push_back(configurationAt(object, target));
    out.segments.push_back(std::move(seg));
    return true;
  }

  JointVector home() const override { return JointVector::Zero(2); }
  const MotionStats& stats() const override { return stats_; }
  void resetStats() { stats_ = MotionStats{}; }

  static JointVector configurationAt(int object, int16_t cell) {
    JointVector q(2);
    q << object, cell;
    return q;
  }

  const std::vector<SyntheticGrasp>& grasps(int object, int16_t where) {
    auto key = std::make_pair(object, where);
    auto it = grasps_.find(key);
    if (it != grasps_.end()) return it->second;
    std::vector<SyntheticGrasp>& gs = grasps_[key];
    if (!random_) {
      gs.push_back(SyntheticGrasp{});
      return gs;
    }
    std::seed_seq seq{seed_, static_cast<unsigned>(object), static_cast<unsigned>(where + 1), 12345u};
    std::mt19937 rng(seq);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int k = std::uniform_int_distribution<int>(params_.min_grasps, params_.max_grasps)(rng);
    for (int g = 0; g < k; ++g) {
      SyntheticGrasp grasp;
      for (int c = 0; c < grid_cells_; ++c) {
        int owner = -1;
        for (int j = 0; j < size(); ++j)
          if (goals_[static_cast<std::size_t>(j)] == c) owner = j;
        if (owner == object) continue;
        if (u(rng) < (owner >= 0 ? params_.p_goal_cell : params_.p_other_cell))
          grasp.cells.set(static_cast<std::size_t>(c));
      }
      for (int j = 0; j < size(); ++j)
        if (j != object && u(rng) < params_.p_start_blocker) grasp.start_blockers |= 1u << j;
      gs.push_back(grasp);
    }
    return gs;
  }

 private:
  std::vector<int> goals_;
  int grid_cells_;
  unsigned seed_;
  bool random_;
  SyntheticParams params_;
  std::map<std::pair<int, int16_t>, std::vector<SyntheticGrasp>> grasps_;
  struct HiddenBlock {
    int object;
    int16_t target;
    int blocker;
    int16_t blocker_where;
    bool thorough_clears;
  };
  std::vector<HiddenBlock> hidden_;
  bool thorough_ = false;
  MotionStats stats_;
};

// A bare scene for the synthetic tests: a rows x cols grid, step 2r (neighbours touch).
inline Scene syntheticScene(int rows = 4, int cols = 6) {
  Scene s;
  s.object_radius = 0.03;
  s.grid = CellGrid(Eigen::Vector2d(0.0, 0.0), 0.06, rows, cols);
  return s;
}

// n objects with starts far off the grid (no cell overlaps them) and goal cells 0..n-1.
inline Instance syntheticInstance(const Scene& scene, int n) {
  Instance inst;
  inst.source = "synthetic";
  for (int k = 0; k < n; ++k) {
    ObjectSpec o;
    o.id = k;
    o.start = Eigen::Vector2d(-1.0, 0.2 * k);
    o.goal_cell = k;
    o.goal = scene.grid.center(k);
    inst.objects.push_back(o);
  }
  return inst;
}

inline std::vector<int> goalCells(const Instance& inst) {
  std::vector<int> g;
  for (const ObjectSpec& o : inst.objects) g.push_back(o.goal_cell);
  return g;
}

}  // namespace shelf::test
