#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/scene/arrangement.h"

namespace shelf {

// One node of the rearrangement search: an arrangement reached from the root by the chain of
// motions through its ancestors.
struct SearchNode {
  Arrangement arrangement;
  JointVector q;    // robot configuration at this node: the end of `motion` (root: given)
  int parent = -1;  // -1 for a root
  Motion motion;    // the move that reached this node from `parent` (empty for a root)
  int level = 0;    // perturbation level: buffers used on the way from the root
  int depth = 0;    // moves from the root
};

// The search tree over arrangements shared by all solvers (mRS, DFS_DP, CIRS, PERTS). Nodes are
// never removed; a solver that fails leaves its partial subtree in place, so a global planner can
// perturb its nodes. The hash map keeps, for each arrangement, the node of lowest perturbation
// level, the first among equals: the DP memo of DFS_DP / CIRS (mRS, which may revisit
// arrangements, adds duplicates freely).
class SearchTree {
 public:
  void clear();
  // Adds a root node (no parent) and returns its index.
  int addRoot(const Arrangement& a, const JointVector& q, int level = 0);
  // Adds a child of `parent` reached by `motion`; q = motion.end() (or the parent's q when the
  // motion has no waypoints). Returns the new node's index.
  int add(int parent, const Arrangement& a, Motion motion, int level);
  // The node of lowest level holding arrangement a (the first among equals), or -1.
  int find(const Arrangement& a) const;
  // Whether a search at `level` should leave arrangement a alone: a node holds it already, or,
  // once revisits are allowed, holds it at `level` or lower (a subtree of a lower level may then
  // pass through an arrangement a higher one reached first, as PERTS needs to find a plan with
  // fewer buffers than one it has).
  bool explored(const Arrangement& a, int level) const {
    const int i = find(a);
    return i >= 0 && (!revisit_at_lower_levels_ || node(i).level <= level);
  }
  void allowRevisitsAtLowerLevels(bool allow) { revisit_at_lower_levels_ = allow; }

  const SearchNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  bool empty() const { return nodes_.empty(); }

  // Node indices from the root of node's chain to `node` (inclusive).
  std::vector<int> pathTo(int node) const;
  // The motions from the root of node's chain to `node`, in execution order.
  Solution traceBack(int node) const;

 private:
  std::vector<SearchNode> nodes_;
  std::unordered_map<Arrangement, int, ArrangementHash> index_;
  bool revisit_at_lower_levels_ = false;
};

// Bit k set when object k stands on its goal cell (goal.where[k]) in a.
uint32_t atGoalMask(const Arrangement& a, const Arrangement& goal);

}  // namespace shelf
