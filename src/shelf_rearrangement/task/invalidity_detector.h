#pragma once
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/scene/arrangement.h"

namespace shelf {

// DetectInvalidity of CIRS (paper Alg. 2) and the constraint check of CIDFS_DP (Alg. 3, line 2).
//
// For every object i not yet at its goal in the root arrangement, and separately for the pick
// side (i at its root position) and the place side (i at its goal cell), the colliding object
// sets of its K grasps are C_i^k = { j != i : goal cell of j is among the cells grasp k touches }.
// A constraint set c is a minimal hitting set of C_i^1 .. C_i^K (a minimal element of the cross
// product, as a set): once every object of c stands on its goal while i has not moved, every
// grasp of i is blocked and i can never be moved monotonically. Moving the last missing member
// o of c to its goal while i is unmoved is therefore an invalid action: it dooms i.
//
// Soundness (pruning never removes a solution):
//  * A grasp's cells come from labels computed with an object standing exactly on each cell;
//    for objects ON cells those labels are conservative (a labeled cell occupied by an object
//    means the exact check of that grasp fails too). Objects at their goals stand exactly on
//    their goal cells, so when every grasp of i touches a cell occupied by an object at its goal,
//    the real motion check fails for every grasp: the move of i is impossible.
//  * We only derive a constraint when EVERY grasp of the side has a non-empty C set. If any grasp
//    of the pick side has an empty C set, no set of goal-placed objects blocks it, so no
//    pick-side constraint exists (same for the place side). Objects still at their starts or in
//    buffers never count as blockers here (they may move away), so the constraint only uses
//    "at goal" facts, which are permanent in a monotone search (an object moves at most once,
//    directly to its goal, and then stays).
//  * Hence in any arrangement where all of c are at their goals and i is not, i stays unmovable
//    in every descendant: the subtree holds no solution, and the arrangement itself can be
//    reached only by paths that all satisfy the same condition. Skipping the move that completes
//    c removes only doomed subtrees. Fewer constraints are always sound, so any fallback below
//    simply drops constraints.
//  * Fallbacks (no pruning for that object and side): an empty grasp list (no grasp reported:
//    we do not trust it as proof of impossibility, the motion layer decides), and an
//    enumeration of hitting sets that exceeds `max_sets` (the cross product can blow up
//    exponentially with K; we give up rather than spend unbounded time).
class InvalidityDetector {
 public:
  struct Constraint {
    uint32_t must_be_at_goal = 0;  // objects that must stand on their goals (including o itself)
    int unmoved = -1;              // object that must not be at its goal yet (it is doomed)
  };
  struct Stats {
    long constraint_sets = 0;  // minimal constraint sets kept (both sides, all objects)
    long fallbacks = 0;        // object sides given up (enumeration cap)
    long grasp_queries = 0;    // graspCells() calls (cache misses)
  };

  // max_sets bounds the minimal hitting sets kept per object side (and so the O(m^2)
  // minimisation work); beyond it that side falls back to no pruning.
  explicit InvalidityDetector(int max_sets = 512) : max_sets_(max_sets) {}

  // Builds A_invalid for the monotone problem root -> goal (goal.where[k] = goal cell of k).
  // graspCells() answers are cached per (object, where) across builds with the same goal (PERTS
  // calls CIRS from many perturbed roots of one instance); a different goal clears the cache.
  void build(MoveOracle& oracle, const Arrangement& root, const Arrangement& goal);

  // True when moving `object` to its goal in an arrangement whose at-goal objects are
  // `at_goal_mask` (bit k: object k on its goal) is invalid. O(constraints of object).
  bool invalidMove(int object, uint32_t at_goal_mask) const;
  // True when some object not at goal is already doomed in this arrangement.
  bool doomed(uint32_t at_goal_mask) const;

  // The minimal constraint sets (as object bitmasks) of object i, pick and place sides merged.
  const std::vector<uint32_t>& constraintSets(int i) const { return sets_[static_cast<std::size_t>(i)]; }
  const std::vector<Constraint>& constraintsTriggeredBy(int o) const { return by_object_[static_cast<std::size_t>(o)]; }
  const Stats& stats() const { return stats_; }

  // Minimal hitting sets of the given sets (bitmasks): the minimal elements of the cross
  // product. Returns false (and leaves `out` empty) when the input is empty, when some input set
  // is empty (nothing can hit it: no constraint), or when the enumeration exceeds max_sets.
  static bool minimalHittingSets(const std::vector<uint32_t>& sets, int max_sets, std::vector<uint32_t>& out);

 private:
  int max_sets_;
  int n_ = 0;
  std::vector<std::vector<uint32_t>> sets_;         // per doomed object i: constraint sets c
  std::vector<std::vector<Constraint>> by_object_;  // per triggering object o
  Stats stats_;
  Arrangement cached_goal_;
  std::map<std::pair<int, int16_t>, std::vector<CellMask>> grasp_cache_;
};

}  // namespace shelf
