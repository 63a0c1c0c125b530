#pragma once
#include <cstdint>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/util/deadline.h"

namespace shelf {

// A lower bound on the buffer visits a plan needs, exact for a relaxed problem.
//
// Relaxation: every object is at its start (S), in a buffer (B) or at its goal (G). An object in
// a buffer is in nobody's way, and motions through the free shelf always exist; only the grasps
// count. A grasp is blocked by an object at its goal when that goal cell is among the cells the
// grasp touches (the test move() makes with the labels), and by an object at its start when the
// grasp's own straight motions collide with it there (MoveOracle::graspStartBlockers). Moves:
//   S -> G  pick at the start and place at the goal        (no buffer)
//   S -> B  pick at the start                             (one buffer visit)
//   B -> G  place at the goal                             (no buffer)
//   G -> B  pick at the goal, to come back later          (two extra moves)
// each allowed when one grasp at each end is clear of the other objects' S and G positions.
// Every real plan maps onto a relaxed one with as many buffer visits (its move conditions are
// stricter), so the relaxed optimum never exceeds the real one; an arrangement the relaxation
// cannot finish from has no plan at all.
//
// The table of optimal costs to the goal over all 3^n relaxed states is built once, backwards
// from the goal (a bucketed Dijkstra), so a query is a lookup.
class BufferBound {
 public:
  static constexpr int kMaxObjects = 13;  // 3^13 states, 1.6 MB
  static constexpr int kUnreachable = 255;

  // Builds the table for start -> goal. Gives up (available() false, every bound 0) when the
  // instance has more than kMaxObjects objects or the deadline passes first.
  void build(MoveOracle& oracle, const Arrangement& start, const Arrangement& goal, const Deadline& deadline);
  bool available() const { return !cost_.empty(); }

  // Buffer visits any plan from a still needs (kUnreachable: no plan from a exists).
  int remaining(const Arrangement& a) const;
  // Objects (bit k: object k) still at their starts in a whose move to a buffer begins a relaxed
  // plan with remaining(a) buffer visits.
  uint32_t optimalBufferMoves(const Arrangement& a) const;

 private:
  struct GraspBlockers {
    uint32_t at_goal = 0;   // objects whose goal cell the grasp touches
    uint32_t at_start = 0;  // objects whose start position blocks the grasp
  };
  enum : uint32_t { kS = 0, kB = 1, kG = 2 };
  // One grasp of the list is clear of the objects at their starts and goals.
  static bool clear(const std::vector<GraspBlockers>& grasps, uint32_t at_start, uint32_t at_goal);
  uint32_t state(const Arrangement& a) const;
  void masks(uint32_t s, uint32_t& at_start, uint32_t& at_goal) const;

  int n_ = 0;
  Arrangement start_, goal_;
  std::vector<uint32_t> pow3_;
  std::vector<std::vector<GraspBlockers>> at_start_, at_goal_;  // per object: grasps where it starts / at its goal
  std::vector<uint8_t> cost_;                                   // per relaxed state (base-3 digits)
};

}  // namespace shelf
