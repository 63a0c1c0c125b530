#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/task/invalidity_detector.h"
#include "shelf_rearrangement/task/plan_progress.h"
#include "shelf_rearrangement/task/search_tree.h"
#include "shelf_rearrangement/util/deadline.h"

namespace shelf {

struct SolveResult {
  bool solved = false;
  bool timed_out = false;  // the deadline expired before the search ended
  int goal_node = -1;      // node holding the goal arrangement when solved
  long moves_tried = 0;    // oracle.move() calls
  long moves_failed = 0;
  long nodes_expanded = 0;  // nodes whose children were generated
  long nodes_added = 0;     // nodes added to the tree
  long pruned_moves = 0;    // moves skipped by the invalidity constraints (CIRS)
  long memo_hits = 0;       // moves skipped because the arrangement was already in the tree
};

// A local monotone solver (paper section IV-A). Grows `tree` from `root_node` towards `goal`:
// every object not at its goal in the root's arrangement moves at most once, directly from where
// it stands to its goal cell (goal.where[k]). New nodes inherit the root's perturbation level and
// the robot configuration at each node is the end of the motion that reached it. When unsolved
// the partial subtree stays in the tree. Polls the deadline in every loop.
class MonotoneSolver {
 public:
  explicit MonotoneSolver(MoveOracle& oracle) : oracle_(oracle) {}
  virtual ~MonotoneSolver() = default;
  virtual const char* name() const = 0;
  virtual SolveResult solve(SearchTree& tree, int root_node, const Arrangement& goal, const Deadline& deadline) = 0;
  // Where every move tried is reported (null: nowhere). Must outlive the solves.
  void setProgress(ProgressReporter* progress) { progress_ = progress; }

 protected:
  // Tries to move `object` from node `from` to its goal; on success adds and returns the child,
  // else -1. Counts into r.
  int tryMove(SearchTree& tree, int from, int object, const Arrangement& goal, const Deadline& deadline,
              SolveResult& r);
  // True (with r marked solved at the root) when the root already is the goal.
  static bool rootIsGoal(const SearchTree& tree, int root_node, const Arrangement& goal, SolveResult& r);
  MoveOracle& oracle_;
  ProgressReporter* progress_ = nullptr;
};

// mRS: plain backtracking over object orders (recursion over permutations, O(n!)); no memo of
// arrangements, so the same arrangement may be reached and expanded again by another order.
class MrsSolver : public MonotoneSolver {
 public:
  using MonotoneSolver::MonotoneSolver;
  const char* name() const override { return "mRS"; }
  SolveResult solve(SearchTree& tree, int root_node, const Arrangement& goal, const Deadline& deadline) override;

 private:
  bool recurse(SearchTree& tree, int node, const Arrangement& goal, const Deadline& deadline, SolveResult& r);
};

// DFS_DP: depth-first over arrangements, each arrangement explored once (an arrangement already
// in the tree is not planned to again), O(2^n). The memo spans every subtree in the tree: under
// PERTS, an arrangement first reached from another root was already explored to exhaustion with
// the same remaining problem (every object not at its goal moves once, directly to its goal) --
// unless that search was cut by the deadline, which then has expired for this search too.
class DfsDpSolver : public MonotoneSolver {
 public:
  using MonotoneSolver::MonotoneSolver;
  const char* name() const override { return "DFSDP"; }
  SolveResult solve(SearchTree& tree, int root_node, const Arrangement& goal, const Deadline& deadline) override;

 protected:
  // CIDFS_DP (paper Alg. 3); `invalid` null gives plain DFS_DP.
  bool recurse(SearchTree& tree, int node, const Arrangement& goal, const InvalidityDetector* invalid,
               const Deadline& deadline, SolveResult& r);
};

// CIRS: DetectInvalidity on the root arrangement, then CIDFS_DP.
class CirsSolver : public DfsDpSolver {
 public:
  explicit CirsSolver(MoveOracle& oracle, int max_constraint_sets = 512)
      : DfsDpSolver(oracle), detector_(max_constraint_sets) {}
  const char* name() const override { return "CIRS"; }
  SolveResult solve(SearchTree& tree, int root_node, const Arrangement& goal, const Deadline& deadline) override;
  const InvalidityDetector& detector() const { return detector_; }

 private:
  InvalidityDetector detector_;
};

// The solver's own spelling ("CIRS", "DFSDP", "mRS") of a method name given in any case, with or
// without '_' and '-' ("dfs_dp"); empty for an unknown name.
std::string monotoneSolverName(const std::string& method);
// The solver named `method` (as monotoneSolverName reads it); null for an unknown name.
std::unique_ptr<MonotoneSolver> makeMonotoneSolver(const std::string& method, MoveOracle& oracle);

}  // namespace shelf
