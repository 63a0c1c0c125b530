#include "shelf_rearrangement/task/monotone_solver.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace shelf {

int MonotoneSolver::tryMove(SearchTree& tree, int from, int object, const Arrangement& goal, const Deadline& deadline,
                            SolveResult& r) {
  // Copies: tree.add may reallocate the node storage.
  const Arrangement before = tree.node(from).arrangement;
  const JointVector q = tree.node(from).q;
  const int level = tree.node(from).level;
  Motion m;
  ++r.moves_tried;
  if (progress_) progress_->moveTried();
  if (!oracle_.move(before, object, goal.where[object], q, deadline, m)) {
    ++r.moves_failed;
    return -1;
  }
  Arrangement after = before;
  after.where[object] = goal.where[object];
  m.object = object;
  m.from = before.where[object];
  m.to = goal.where[object];
  ++r.nodes_added;
  return tree.add(from, after, std::move(m), level);
}

bool MonotoneSolver::rootIsGoal(const SearchTree& tree, int root_node, const Arrangement& goal, SolveResult& r) {
  if (tree.node(root_node).arrangement != goal) return false;
  r.solved = true;
  r.goal_node = root_node;
  return true;
}

// ---- mRS ----

SolveResult MrsSolver::solve(SearchTree& tree, int root_node, const Arrangement& goal, const Deadline& deadline) {
  SolveResult r;
  if (rootIsGoal(tree, root_node, goal, r)) return r;
  r.solved = recurse(tree, root_node, goal, deadline, r);
  r.timed_out = !r.solved && deadline.expired();
  return r;
}

bool MrsSolver::recurse(SearchTree& tree, int node, const Arrangement& goal, const Deadline& deadline, SolveResult& r) {
  ++r.nodes_expanded;
  const Arrangement cur = tree.node(node).arrangement;
  for (int o = 0; o < cur.count; ++o) {
    if (deadline.expired()) return false;
    if (cur.where[o] == goal.where[o]) continue;
    const int child = tryMove(tree, node, o, goal, deadline, r);
    if (child < 0) continue;
    if (tree.node(child).arrangement == goal) {
      r.goal_node = child;
      return true;
    }
    if (recurse(tree, child, goal, deadline, r)) return true;
  }
  return false;
}

// ---- DFS_DP / CIDFS_DP ----

SolveResult DfsDpSolver::solve(SearchTree& tree, int root_node, const Arrangement& goal, const Deadline& deadline) {
  SolveResult r;
  if (rootIsGoal(tree, root_node, goal, r)) return r;
  r.solved = recurse(tree, root_node, goal, nullptr, deadline, r);
  r.timed_out = !r.solved && deadline.expired();
  return r;
}

bool DfsDpSolver::recurse(SearchTree& tree, int node, const Arrangement& goal, const InvalidityDetector* invalid,
                          const Deadline& deadline, SolveResult& r) {
  ++r.nodes_expanded;
  const Arrangement cur = tree.node(node).arrangement;
  const uint32_t at_goal = atGoalMask(cur, goal);
  for (int o = 0; o < cur.count; ++o) {
    if (deadline.expired()) return false;
    if (at_goal & (1u << o)) continue;
    if (invalid && invalid->invalidMove(o, at_goal)) {  // Alg. 3 line 2
      ++r.pruned_moves;
      continue;
    }
    Arrangement next = cur;
    next.where[o] = goal.where[o];
    if (tree.explored(next, tree.node(node).level)) {  // explored already (this or an earlier subtree)
      ++r.memo_hits;
      continue;
    }
    const int child = tryMove(tree, node, o, goal, deadline, r);
    if (child < 0) continue;
    if (next == goal) {
      r.goal_node = child;
      return true;
    }
    if (recurse(tree, child, goal, invalid, deadline, r)) return true;
  }
  return false;
}

// ---- CIRS ----

SolveResult CirsSolver::solve(SearchTree& tree, int root_node, const Arrangement& goal, const Deadline& deadline) {
  SolveResult r;
  if (rootIsGoal(tree, root_node, goal, r)) return r;
  const Arrangement root = tree.node(root_node).arrangement;
  detector_.build(oracle_, root, goal);  // Alg. 1 line 1: DetectInvalidity
  if (detector_.doomed(atGoalMask(root, goal))) {
    // Some object is blocked at the root already by goal-placed objects: nothing to search.
    ++r.pruned_moves;
    return r;
  }
  r.solved = recurse(tree, root_node, goal, &detector_, deadline, r);
  r.timed_out = !r.solved && deadline.expired();
  return r;
}

std::string monotoneSolverName(const std::string& method) {
  std::string m;
  for (char c : method)
    if (c != '_' && c != '-') m.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
  if (m == "CIRS") return "CIRS";
  if (m == "DFSDP") return "DFSDP";
  if (m == "MRS") return "mRS";
  return "";
}

std::unique_ptr<MonotoneSolver> makeMonotoneSolver(const std::string& method, MoveOracle& oracle) {
  const std::string name = monotoneSolverName(method);
  if (name == "CIRS") return std::make_unique<CirsSolver>(oracle);
  if (name == "DFSDP") return std::make_unique<DfsDpSolver>(oracle);
  if (name == "mRS") return std::make_unique<MrsSolver>(oracle);
  return nullptr;
}

}  // namespace shelf
