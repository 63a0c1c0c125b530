#include "synthetic_cases.h"

#include "shelf_rearrangement/task/search_tree.h"

namespace shelf::test {

CellMask cells(std::initializer_list<int> cs) {
  CellMask m;
  for (int c : cs) m.set(static_cast<std::size_t>(c));
  return m;
}

::testing::AssertionResult replays(SyntheticOracle& oracle, const Arrangement& start, const Arrangement& goal,
                                   const JointVector& q0, const Solution& s) {
  Arrangement a = start;
  JointVector q = q0;
  for (std::size_t k = 0; k < s.motions.size(); ++k) {
    const Motion& m = s.motions[k];
    if (m.from != a.where[m.object]) return ::testing::AssertionFailure() << "move " << k << " from wrong place";
    if (!oracle.feasible(a, m.object, m.to)) return ::testing::AssertionFailure() << "move " << k << " infeasible";
    if (!m.start().isApprox(q) && !(m.start() - q).isZero())
      return ::testing::AssertionFailure() << "move " << k << " does not start where the last ended";
    a.where[m.object] = m.to;
    q = m.end();
  }
  if (a != goal) return ::testing::AssertionFailure() << "final arrangement is not the goal";
  return ::testing::AssertionSuccess();
}

PlannerSettings firstPlanSettings() {
  PlannerSettings s;
  s.perts_improve_effort = 0.0;
  s.perts_model_move_budget = 0;
  return s;
}

SolverRun runSolver(MonotoneSolver& solver, SyntheticOracle& oracle, const Arrangement& start, const Arrangement& goal,
                    const Deadline& deadline) {
  oracle.resetStats();
  SearchTree tree;
  const int root = tree.addRoot(start, oracle.home());
  SolverRun run;
  run.r = solver.solve(tree, root, goal, deadline);
  run.oracle_moves = oracle.stats().moves_planned;
  run.tree_size = tree.size();
  if (run.r.solved) run.solution = tree.traceBack(run.r.goal_node);
  return run;
}

OneBuffer::OneBuffer() {
  oracle.setGrasps(0, Arrangement::kAtStart, {SyntheticGrasp{CellMask{}, 1u << 1}});
  oracle.setGrasps(0, 0, {SyntheticGrasp{cells({1}), 0}});
}

bool monotone(const Scene& scene, const Instance& inst, unsigned seed, const SyntheticParams& params) {
  SyntheticOracle o(goalCells(inst), scene.grid.size(), seed, true, params);
  DfsDpSolver dfs(o);
  return runSolver(dfs, o, Arrangement::start(inst), Arrangement::goal(inst)).r.solved;
}

PertsResult pertsSearchingOn(const Scene& scene, const Instance& inst, SyntheticOracle& oracle, unsigned seed,
                             bool drop_buffers) {
  CirsSolver cirs(oracle);
  PlannerSettings opt = firstPlanSettings();
  opt.perts_drop_buffers = drop_buffers;
  opt.perts_improve_effort = 20.0;
  Perts perts(scene, inst, oracle, cirs, opt, seed);
  return perts.solve(Arrangement::start(inst), Arrangement::goal(inst), oracle.home(), Deadline::in(2.0));
}

::testing::AssertionResult feasiblePlan(SyntheticOracle& oracle, Arrangement a, const Arrangement& goal,
                                        const std::vector<GraspModelSearch::Action>& plan) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!oracle.feasible(a, plan[i].object, plan[i].to))
      return ::testing::AssertionFailure() << "action " << i << " infeasible";
    a.where[plan[i].object] = plan[i].to;
  }
  if (a != goal) return ::testing::AssertionFailure() << "the actions do not end at the goal";
  return ::testing::AssertionSuccess();
}

int bufferVisits(const std::vector<GraspModelSearch::Action>& plan, const Arrangement& goal) {
  int visits = 0;
  for (const GraspModelSearch::Action& a : plan) visits += a.to != goal.where[a.object];
  return visits;
}

ModelCase::ModelCase(const Scene& scene, unsigned seed)
    : inst(test::syntheticInstance(scene, 5 + static_cast<int>(seed % 4))),
      start(Arrangement::start(inst)),
      goal(Arrangement::goal(inst)),
      oracle(test::goalCells(inst), scene.grid.size(), seed, true, params()) {
  bound.build(oracle, start, goal, Deadline::never());
}

GraspModelSearch::Outcome fewestBuffers(GraspModelSearch& model, int most, int& buffers,
                                        std::vector<GraspModelSearch::Action>& plan) {
  GraspModelSearch::Outcome outcome = GraspModelSearch::Outcome::NoPlan;
  for (; buffers <= most; ++buffers) {
    outcome = model.find(buffers, 100000000, Deadline::never(), plan);
    if (outcome != GraspModelSearch::Outcome::NoPlan) break;
  }
  return outcome;
}

HiddenBlockOnFirstPlan::HiddenBlockOnFirstPlan() {
  const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
  BufferBound bound;
  bound.build(oracle, start, goal, Deadline::never());
  GraspModelSearch model(scene, inst, oracle, start, goal, bound);
  std::vector<GraspModelSearch::Action> plan;
  if (model.find(1, 100000, Deadline::never(), plan) != GraspModelSearch::Outcome::Found) return;
  mover = plan.front().object;
  blocker = mover == 0 ? 1 : 0;
  oracle.addHiddenBlock(mover, plan.front().to, blocker, Arrangement::kAtStart);
}

}  // namespace shelf::test
