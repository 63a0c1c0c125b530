#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/task/buffer_bound.h"
#include "shelf_rearrangement/util/deadline.h"

namespace shelf {

// A search for plans with few buffer visits in a model of the problem that sees only the grasps.
// Unlike BufferBound's relaxation, buffers are real cells: an object parked on one blocks the
// grasps that touch it, and must be picked from there again. A move of object o to cell t is
// possible in the model when t is free, and one grasp where o stands and one at t are clear: their
// cells free of the other objects on cells, their straight motions clear of the objects at their
// starts (the first tests ManipulationPlanner::move makes, before it plans any path). The plans
// it finds are candidates that PERTS then plans for real. A move that fails there is passed back
// (learnFailure), reduced to the objects that make it fail, and the model leaves out that move
// wherever these objects stand where they stood.
//
// The search is a depth-first search for a plan with at most a given number of buffer visits,
// pruned with BufferBound (a lower bound for the model too: the model's moves are a subset of
// the relaxation's) and where an object at its goal is in the way of every grasp of one still to
// move, each arrangement explored once per cost. Its moves are PERTS's: an object goes to its
// goal, or to a buffer from its start or another buffer, and never leaves its goal. Moves to
// goals come first, then buffer moves: of the objects in the way of the most grasps, to the
// cells in the way of the fewest.
class GraspModelSearch {
 public:
  struct Action {
    int object;
    int16_t to;
  };
  enum class Outcome {
    Found,       // a plan within the buffers asked for
    NoPlan,      // none exists in the model (with the moves learnt to fail left out)
    NotFound,    // none among the moves a narrow search tries (see Breadth)
    OutOfBudget  // the node budget or the deadline ran out first
  };
  // The choices a search tries at each arrangement (0: all of them, a complete search). The
  // first plan of a complete search can take longer than any budget in a model of many objects:
  // its depth-first order spends the buffers early and then searches all through what is left.
  // A narrow search tries only the most promising buffer moves, and so finds plans there soon,
  // but proves none absent.
  struct Breadth {
    int movers = 0;  // objects tried for buffer moves, in the order of orderedMovers
    int cells = 0;   // cells each is tried at: the first of orderedBufferCells it can be placed on
  };

  // For the problem start -> goal; the grasps are read from the oracle as the search needs them.
  // `bound` must be built for the same problem and outlive the search.
  GraspModelSearch(const Scene& scene, const Instance& instance, MoveOracle& oracle, const Arrangement& start,
                   const Arrangement& goal, const BufferBound& bound);

  // A plan from the start with at most max_buffers buffer visits (the first one found), in
  // `plan`. At most max_checks checks are made: one per arrangement expanded, one per object
  // tested for a pick and one per target tested for a place, so the budget follows the time. A
  // search with the max_buffers and breadth of the last one skips the arrangements that one
  // showed to lead to no plan.
  Outcome find(int max_buffers, long max_checks, const Deadline& deadline, std::vector<Action>& plan, Breadth breadth);
  Outcome find(int max_buffers, long max_checks, const Deadline& deadline, std::vector<Action>& plan) {
    return find(max_buffers, max_checks, deadline, plan, Breadth());
  }
  long checksMade() const { return checks_; }

  // The motion layer failed to move `object` from `before` to `to` (not for lack of time). The
  // other objects are taken away one at a time (Arrangement::kAbsent) while the move still
  // fails, which leaves a set of objects each needed for the failure; from then on the model
  // forbids the move whenever all of them stand where they stood in `before` (and the mover
  // where it stood). That holds for a motion layer that fails less with fewer objects in the
  // way, as a roadmap search does, up to its repair bound and the robot's start `q`; a conflict
  // that does not hold hides candidates but never lets a plan through, as each is planned for
  // real. Each removal costs one move() call, counted in moves_tried.
  void learnFailure(const Arrangement& before, int object, int16_t to, const JointVector& q, const Deadline& deadline,
                    long& moves_tried);
  struct Conflict {
    uint32_t objects;   // these objects ...
    Arrangement where;  // ... standing here (and the mover at where.where[mover]) forbid the move
    int next;           // the next conflict of the same (mover, target), or -1
  };
  long conflicts() const { return static_cast<long>(conflicts_.size()); }
  const Conflict& conflict(int i) const { return conflicts_[static_cast<std::size_t>(i)]; }

 private:
  struct ModelGrasp {
    CellMask cells;           // cells the grasp touches (labels)
    uint32_t start_blockers;  // objects whose start positions block its straight motions
  };
  struct Place {  // the grasps of one position: [first, first + count) of grasps_
    int first = 0, count = 0;
    CellMask reach;  // the cells any of them touches
    bool loaded = false;
  };

  bool clearGrasp(const Place& p, const CellMask& others_cells, uint32_t others_at_start) const;
  // The grasps of `object` at `where` (a cell or Arrangement::kAtStart), read on first use.
  const Place& placeOf(int object, int16_t where);
  // The cells of the objects on cells other than `object`.
  CellMask othersCells(int object) const;
  // Whether `object` can be picked where it stands in cur_, and placed at `to`.
  bool canPick(int object);
  bool canPlace(int object, int16_t to, const CellMask& others_cells);
  // Per object still to move, the cells its grasps touch where it stands and at its goal (none
  // for an object at its goal): what a buffer or an object standing there would be in the way of.
  using Reaches = std::array<CellMask, kMaxObjects>;
  void reaches(Reaches& out);
  // Per buffer cell, the objects whose reach holds it.
  using InTheWay = std::array<uint8_t, kMaxCells>;
  void countInTheWay(const Reaches& reach, InTheWay& out) const;
  // The buffer cells other than `object`'s own, fewest in the way first: in the reaches of the
  // other objects.
  int orderedBufferCells(int object, const Reaches& reach, const InTheWay& in_way,
                         std::array<int16_t, kMaxCells>& out) const;
  // The objects of `pickable` to try buffer moves of, in order: those whose visit begins a plan of
  // the relaxation with its fewest buffers first, then those in the reach of the most others.
  int orderedMovers(uint32_t pickable, const Reaches& reach, std::array<int8_t, kMaxObjects>& out) const;
  // Objects at their goals never leave them: true when an object still to move has every grasp
  // where it stands, or every grasp at its goal, touching the cell of one of them.
  bool settledInTheWay();
  // From cur_, at cost g; `parked` is the object the last move took to a buffer (-1: none), which
  // is not moved on to another buffer at once (the move straight there is cheaper).
  bool search(int g, int parked);
  // Records the cost at which arrangement cur_ is explored; false when it was explored at that
  // cost or lower already.
  bool visit(int g);
  static uint64_t memoKey(const Arrangement& a);
  // The memo's slot of `key`: the one holding it, or the empty one where it would go.
  std::size_t memoSlot(uint64_t key) const;
  // Twice the slots, to keep the memo at most half full: the size a search needs is not known
  // before it ends, and doubling makes the copies rare.
  void growMemo();

  int n_ = 0;
  int max_buffers_ = 0;
  long max_checks_ = 0;
  long checks_ = 0;
  long expanded_ = 0;  // arrangements, to look at the deadline now and then
  bool out_of_budget_ = false;
  const Deadline* deadline_ = nullptr;
  Arrangement goal_;
  const BufferBound& bound_;
  MoveOracle& oracle_;
  std::vector<Conflict> conflicts_;
  std::vector<int> first_conflict_;  // per (mover, target cell): a list through Conflict::next
  std::vector<ModelGrasp> grasps_;
  std::vector<Place> places_;            // per object: per cell, then its start
  std::vector<uint32_t> start_overlap_;  // per cell: objects whose start stands on it
  std::vector<CellMask> start_cells_;    // per object: the cells its start overlaps
  std::vector<int16_t> buffer_cells_;    // cells that are no object's goal
  // Search state: the current arrangement, its objects on cells and at their starts.
  Arrangement cur_;
  CellMask on_cells_;
  uint32_t at_start_ = 0;
  std::vector<Action> stack_;
  static constexpr uint8_t kUnexplored = 255;
  std::vector<uint64_t> memo_keys_;  // open addressing; 0 = empty
  std::vector<uint8_t> memo_cost_;   // the lowest cost explored at (kUnexplored: none)
  std::size_t memo_filled_ = 0;
  Breadth breadth_;
  int memo_buffers_ = -1;  // the max_buffers, breadth and conflicts the memo was made for
  Breadth memo_breadth_;
  long memo_conflicts_ = 0;
  bool memo_complete_ = false;  // the last search ended within its budget
};

}  // namespace shelf
