#pragma once
// Synthetic search cases shared by the tests of the monotone solvers, the buffer bound, the grasp
// model and PERTS: the hand-made one-buffer instance, random grasp-model cases, and checks of
// plans against the synthetic oracle's ground truth.
#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>

#include "shelf_rearrangement/task/buffer_bound.h"
#include "shelf_rearrangement/task/grasp_model_search.h"
#include "shelf_rearrangement/task/monotone_solver.h"
#include "shelf_rearrangement/task/perts.h"
#include "shelf_rearrangement/task/planner_settings.h"
#include "synthetic_oracle.h"

namespace shelf::test {

CellMask cells(std::initializer_list<int> cs);

// PERTS as these tests run it unless they say otherwise: the first plan is returned, and no
// grasp-model candidates are planned first (the shipped config asks for both).
PlannerSettings firstPlanSettings();

// Replays a solution against the oracle's ground truth: every move feasible where it happens,
// each motion starting where the last ended, the final arrangement the goal.
::testing::AssertionResult replays(SyntheticOracle& oracle, const Arrangement& start, const Arrangement& goal,
                                   const JointVector& q0, const Solution& s);

struct SolverRun {
  SolveResult r;
  long oracle_moves = 0;
  int tree_size = 0;
  Solution solution;
};

// Runs `solver` from a fresh tree rooted at `start`, counting the oracle's moves.
SolverRun runSolver(MonotoneSolver& solver, SyntheticOracle& oracle, const Arrangement& start, const Arrangement& goal,
                    const Deadline& deadline = Deadline::never());

// Whether DFS_DP, complete over monotone plans, solves the instance with a fresh oracle of this
// seed and params: the tests of buffers skip the instances that need none.
bool monotone(const Scene& scene, const Instance& inst, unsigned seed, const SyntheticParams& params = {});

// PERTS(CIRS) searching on after its first plan (perts_improve_effort 20, 2 s), as the tests
// that compare its buffers with the first plan's or the grasp model's run it.
PertsResult pertsSearchingOn(const Scene& scene, const Instance& inst, SyntheticOracle& oracle, unsigned seed,
                             bool drop_buffers);

// The hand-made non-monotone instance: object 0 cannot be picked while 1 is at its start and
// cannot be placed while 1 is at its goal; 1 must visit a buffer. Object 2 is free.
struct OneBuffer {
  Scene scene = test::syntheticScene();
  Instance inst = test::syntheticInstance(scene, 3);
  SyntheticOracle oracle{test::goalCells(inst), scene.grid.size(), 1, /*random=*/false};
  OneBuffer();
};

// Whether the model's actions are a plan in the synthetic oracle's ground truth.
::testing::AssertionResult feasiblePlan(SyntheticOracle& oracle, Arrangement a, const Arrangement& goal,
                                        const std::vector<GraspModelSearch::Action>& plan);

// How many of the plan's actions put an object elsewhere than its goal.
int bufferVisits(const std::vector<GraspModelSearch::Action>& plan, const Arrangement& goal);

// A synthetic instance for the model's tests: grasps that often touch free cells, so buffers get
// in the way and the bound is often loose.
struct ModelCase {
  Instance inst;
  Arrangement start, goal;
  SyntheticOracle oracle;
  BufferBound bound;
  static test::SyntheticParams params() {
    test::SyntheticParams p;
    p.p_other_cell = 0.25;
    return p;
  }
  ModelCase(const Scene& scene, unsigned seed);
};

// The model's plan with the fewest buffers, `buffers` or more: the outcome of the last search,
// and in `buffers` the count it was asked for.
GraspModelSearch::Outcome fewestBuffers(GraspModelSearch& model, int most, int& buffers,
                                        std::vector<GraspModelSearch::Action>& plan);

// Calls fn(seed, case, model) on the synthetic model cases from seed 1000 on whose bound allows
// a plan, until fn has counted `wanted` of them (it returns whether it counted one) or the seeds
// run out. Returns the count.
template <class Fn>
int forModelCases(const Scene& scene, int wanted, Fn fn) {
  int counted = 0;
  for (unsigned seed = 1000; seed < 1400 && counted < wanted; ++seed) {
    ModelCase mc(scene, seed);
    if (mc.bound.remaining(mc.start) == BufferBound::kUnreachable) continue;
    GraspModelSearch model(scene, mc.inst, mc.oracle, mc.start, mc.goal, mc.bound);
    counted += fn(seed, mc, model);
  }
  return counted;
}

// A blockage no grasp shows, met by the model's first plan for the one-buffer instance: its
// first move fails while another object stands at its start. (A conflict holds for the place
// the mover is picked from: a blockage of a move from a buffer would be learnt once per buffer.)
struct HiddenBlockOnFirstPlan : OneBuffer {
  int mover = -1, blocker = -1;
  HiddenBlockOnFirstPlan();
};

}  // namespace shelf::test
