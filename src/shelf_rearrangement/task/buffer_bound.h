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
// Objects that never block each other's grasps, directly or through others, are independent:
// the optimum is the sum of the optima of these groups. Each group's table of optimal costs over
// its 3^k relaxed states is built once, backwards from the goal (a bucketed Dijkstra), so a
// query is a few lookups. A group larger than max_group is split, its objects' blockers in the
// other parts ignored: the sum stays a lower bound (a plan restricted to a part is a plan of the
// part, its moves only less constrained), no longer the exact optimum (exact() false).
class BufferBound {
 public:
  static constexpr int kMaxGroup = 13;  // 3^13 states, 1.6 MB, 0.4 s with the grasps' blockers
  static constexpr int kUnreachable = 255;

  explicit BufferBound(int max_group = kMaxGroup) : max_group_(max_group) {}

  // Builds the tables for start -> goal. Gives up (available() false, every bound 0) when the
  // deadline passes first.
  void build(MoveOracle& oracle, const Arrangement& start, const Arrangement& goal, const Deadline& deadline);
  bool available() const { return available_; }
  // The bound is the relaxation's optimum: no group was split.
  bool exact() const { return exact_; }
  // The largest group's object count (the tables cost 3^k each).
  int largestGroup() const;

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
  // Objects as bits of the group's own numbering (bit i: members[i]).
  struct Group {
    std::vector<int> members;
    std::vector<uint32_t> pow3;                                 // 3^i
    std::vector<std::vector<GraspBlockers>> at_start, at_goal;  // per member: grasps where it starts / at its goal
    std::vector<uint8_t> cost;                                  // per relaxed state (base-3 digits)
    uint32_t state(const Arrangement& a, const Arrangement& start, const Arrangement& goal) const;
    void masks(uint32_t s, uint32_t& at_start, uint32_t& at_goal) const;
    // Fills cost; false when the deadline passed first.
    bool solve(const Deadline& deadline);
  };
  enum : uint32_t { kS = 0, kB = 1, kG = 2 };
  // The grasps of a list that no other grasp of it is clear whenever they are.
  static std::vector<GraspBlockers> withoutDominated(std::vector<GraspBlockers> grasps);
  // One grasp of the list is clear of the objects at their starts and goals.
  static bool clear(const std::vector<GraspBlockers>& grasps, uint32_t at_start, uint32_t at_goal);
  // Objects into groups of at most max_group_, by who blocks whom (deps[o]: the objects o's grasps
  // depend on).
  std::vector<std::vector<int>> partition(const std::vector<uint32_t>& deps);

  int max_group_;
  bool available_ = false, exact_ = false;
  Arrangement start_, goal_;
  std::vector<Group> groups_;
};

}  // namespace shelf
