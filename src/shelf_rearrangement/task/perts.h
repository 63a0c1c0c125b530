#pragma once
#include <limits>
#include <map>
#include <random>
#include <unordered_set>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/task/buffer_bound.h"
#include "shelf_rearrangement/task/grasp_model_search.h"
#include "shelf_rearrangement/task/monotone_solver.h"
#include "shelf_rearrangement/task/plan_progress.h"
#include "shelf_rearrangement/task/plan_statistics.h"
#include "shelf_rearrangement/task/plan_status.h"
#include "shelf_rearrangement/task/planner_settings.h"
#include "shelf_rearrangement/task/search_tree.h"
#include "shelf_rearrangement/util/deadline.h"

namespace shelf {

struct PertsResult {
  // Solved (a plan, not validated yet), BlockedInEveryOrder (the buffer bound proves none
  // exists), TimeLimit or SearchExhausted.
  PlanStatus status = PlanStatus::Error;
  Solution solution;
  PlanStatistics stats;  // the buffers, bounds, grasp model and moves of the search
  // The search itself, not reported beyond PERTS.
  long perturbations = 0;          // successful perturbations (nodes added with a buffer)
  long perturbation_attempts = 0;  // perturbation moves tried
  long local_solves = 0;
  long nodes = 0;           // tree size at the end
  long nodes_expanded = 0;  // summed over the local solves
  bool solved() const { return status == PlanStatus::Solved; }
};

// PERTS (paper Alg. 4): a global planner over subtrees grown by any monotone solver. The first
// subtree grows from the start; while the goal is not in the tree and time remains, a node is
// selected (seeded RNG, low perturbation levels first), perturbed (an object not at its goal moved
// to a free buffer cell; mostly one whose buffer visit begins a plan of the relaxation with the
// fewest buffers) and a new subtree grown from the perturbed node, at one level more. Nodes from
// which the relaxation proves no plan exists are never selected. Optionally
// (perts_model_move_budget), when the first subtree holds no plan, the candidates of
// GraspModelSearch are planned first: a plan found so counts as the first plan, and
// perturbations then search for one with fewer buffers.
class Perts {
 public:
  // The perts_* settings are PERTS's; `seed` drives its node selection and perturbations.
  Perts(const Scene& scene, const Instance& instance, MoveOracle& oracle, MonotoneSolver& local,
        const PlannerSettings& settings, unsigned seed);
  PertsResult solve(const Arrangement& start, const Arrangement& goal, const JointVector& q_start,
                    const Deadline& deadline);
  const SearchTree& tree() const { return tree_; }
  // Where solve() reports its stages, moves and best plan (null: nowhere). Must outlive it.
  void setProgress(ProgressReporter* progress) { progress_ = progress; }

  // Cells an object (other than `object`) could be parked on in arrangement a: no object's
  // footprint on it or within 2r of its centre, and not the goal cell of any object (into cells).
  void bufferCells(const Arrangement& a, const Arrangement& goal, int object, std::vector<int>& cells) const;

  // The search stops at the first plan, whose buffer visits reflect the order in which it
  // happened to explore. For each visit of an object to a buffer, two edits are tried: leave the
  // object where it stood until its next move, or take it straight to its goal (dropping its
  // later moves); the moves from the edit on are planned again and the edited plan is kept when
  // they all succeed. Repeated until no edit succeeds or time runs out. Returns the number of
  // moves removed; every move planned is added to moves_tried.
  int dropBuffers(Solution& s, const Arrangement& start, const Arrangement& goal, const JointVector& q_start,
                  const Deadline& deadline, long& moves_tried);

  // The fewest buffers a plan of PERTS's moves can have, as far as proven: the relaxation's
  // count (bound_), raised by one for each count from there on with which a search of the grasp
  // model, no move learnt to fail, finds no plan; at most `buffers` (the plan's: then it is
  // optimal). The model's move tests are the first ManipulationPlanner::move makes and its
  // buffers are every cell no goal takes, so each plan of PERTS's moves is a plan of the model:
  // none there, none at all. Stops at a count the model has a plan with or its check budget
  // (settings perts_prove_checks) runs out at.
  int provenBufferBound(const Arrangement& start, const Arrangement& goal, int buffers, const Deadline& deadline);

  // A plan with as few buffer visits as the grasp model allows: GraspModelSearch proposes a plan
  // with min_buffers visits (or fewer) and its moves are planned, thoroughly (MoveOracle::
  // setThorough: a learnt failure costs every later candidate); a move that fails is learnt by
  // the model, which proposes again; when it has none left with that many, one more visit is
  // allowed. Once a complete search runs out of budget, the counts are searched narrowly
  // (GraspModelSearch::Breadth), in a few breadths each. Ends at the first candidate whose moves
  // all succeed (true, in `plan`), or after max_moves moves planned (all counted in
  // stats.moves_tried), or at the deadline. Fills the grasp model's figures of stats.
  bool planWithModel(const Arrangement& start, const Arrangement& goal, const JointVector& q_start, int min_buffers,
                     long max_moves, const Deadline& deadline, Solution& plan, PlanStatistics& stats);

 private:
  using Action = GraspModelSearch::Action;
  // The best plan found so far: a goal node of the tree and/or the grasp model's plan.
  struct Incumbent {
    int goal_node = -1;
    Solution model_plan;
    int model_level = std::numeric_limits<int>::max();  // model_plan's buffers (int max: none)
  };
  // The search state of the last solve() cleared, the RNG seeded again.
  void reset();
  // The fewest buffers of a plan found (int max: none yet).
  int bestLevel(const Incumbent& best) const;
  // Progress reports (nothing without a reporter).
  void reportStage(PlanStage stage, const PertsResult& res);
  void reportBest(const Incumbent& best);
  // Perturbs nodes and grows subtrees from them until the deadline, or the move budget once a
  // plan is found, or nothing is left to perturb.
  void perturbUntilDone(const Arrangement& goal, const Deadline& deadline, Incumbent& best, PertsResult& res);
  // Perturbs node `sel` and grows a subtree from the new node; false when no move was planned
  // (nothing to perturb, or explored or failed before).
  bool perturbAndGrow(int sel, const Arrangement& goal, const Deadline& deadline, Incumbent& best, PertsResult& res);
  // The status, and the best plan with the buffer visits it can do without dropped.
  void finish(const Arrangement& start, const Arrangement& goal, const JointVector& q_start, const Deadline& deadline,
              Incumbent& best, PertsResult& res);
  // Plans the actions after the ones s holds motions for (its motions are the plan's first
  // moves, kept); an action moving an object to where it stands is dropped. False at the first
  // move that fails.
  bool replan(const std::vector<Action>& actions, Solution& s, const Arrangement& start, const JointVector& q_start,
              const Deadline& deadline, long& moves_tried);

  // A node to perturb whose key (see PlannerSettings::perts_attempts_per_node) is max_key or lower
  // (-1: none).
  int selectNode(const Arrangement& goal, int max_key);
  bool informedPerturbation(const Arrangement& cur, const Arrangement& goal, int& object, int& cell);
  const std::vector<CellMask>& graspMasks(int object, int16_t where);
  std::map<std::pair<int, int16_t>, std::vector<CellMask>> grasp_masks_;
  struct DrawScratch {  // informedPerturbation's buffers, kept between draws
    std::vector<int> interference, movable, cells, best;
    std::vector<double> weight;
    std::vector<CellMask> used;
  } draw_;
  const Scene& scene_;
  const Instance& instance_;
  MoveOracle& oracle_;
  MonotoneSolver& local_;
  PlannerSettings settings_;
  unsigned seed_;
  SearchTree tree_;
  std::mt19937 rng_;
  BufferBound bound_;
  bool bound_keys_ = false;                 // nodes keyed by the bound (after the first plan), not by level
  std::map<int, std::vector<int>> by_key_;  // selectable nodes per key
  std::map<int, long> attempts_;            // perturbation attempts per key
  // Perturbations whose move failed, as hashed (arrangement, object, cell) keys: drawn again
  // they are skipped, not planned again. The move would be the same (an arrangement has one
  // node under CIRS and DFS_DP; under mRS another node of it differs only in where the robot
  // starts).
  std::unordered_set<uint64_t> failed_;
  int scanned_ = 0;  // tree nodes already sorted into by_key_
  ProgressReporter* progress_ = nullptr;
};

}  // namespace shelf
