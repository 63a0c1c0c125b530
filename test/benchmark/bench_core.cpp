// Micro-benchmarks of the foundation (Google Benchmark):
//   BM_CollisionCheck: one exact check of the arm against the shelf and 12 objects at the goal
//     cells (setConfiguration + robotValid + clearOfObjects), cycling through a fixed list of
//     random configurations whose tool lies in the shelf above the objects.
//   BM_LinkPoses / BM_LinkPosesReference: the pose of every link, by the collision checks'
//     chain product and by KDL's recursive solver (the validator's), same configurations.
//   BM_IkSolve: one IK solve of a random reachable target (FK of a random configuration) from a
//     random seed.
// Run: micro_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "shelf_rearrangement/collision/collision_world.h"
#include "shelf_rearrangement/grasps/grasp_set.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/task/config.h"
#include "shelf_rearrangement/validation/solution_validator.h"

using namespace shelf;

namespace {

const Config& config() {
  static const Config c = loadConfig(defaultScenePath());
  return c;
}
const Scene& scene() { return config().scene; }
std::shared_ptr<const RobotModel> robot() {
  static const auto r = RobotModel::load(config().robot);
  return r;
}

// Configurations with the tool point in the roadmap's biased region (in the shelf above the
// objects), approach yaw from the grasp set, as the roadmap samples them.
std::vector<JointVector> toolInShelfConfigurations(CollisionWorld& world, int n, unsigned seed) {
  const Config& c = config();
  GraspGenerator gen(world, c.grasp, c.collision);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<JointVector> out;
  for (int tries = 0; static_cast<int>(out.size()) < n && tries < 100 * n; ++tries) {
    const Eigen::Vector3d p =
        c.roadmap.biased_region_min.array() +
        (c.roadmap.biased_region_max - c.roadmap.biased_region_min).array() * Eigen::Array3d(u(rng), u(rng), u(rng));
    const double yaw = c.grasp.approach_yaws[rng() % c.grasp.approach_yaws.size()];
    Eigen::Isometry3d t = gen.toolTarget(p.head<2>(), yaw, 0.0);
    t.translation() = p;
    JointVector q;
    if (world.kinematics().solve(t, uniformConfiguration(*robot(), rng), rng, q, 5)) out.push_back(q);
  }
  return out;
}

// The 12 objects standing at their goal cells.
std::vector<Eigen::Vector2d> goalObjects() {
  std::vector<Eigen::Vector2d> objects;
  for (int c : scene().goal_cells) objects.push_back(scene().grid.center(c));
  return objects;
}

void BM_CollisionCheck(benchmark::State& state) {
  const Config& c = config();
  const Scene& s = c.scene;
  CollisionWorld world(s, robot(), c.ik);
  const std::vector<JointVector> qs = toolInShelfConfigurations(world, 256, 11);
  const std::vector<Eigen::Vector2d> objects = goalObjects();
  const double margin = c.collision.safety_margin;
  std::size_t i = 0;
  long valid = 0;
  for (auto _ : state) {
    world.setConfiguration(qs[i]);
    const bool ok =
        world.robotValid(margin) && world.clearOfObjects(objects.data(), static_cast<int>(objects.size()), margin);
    valid += ok;
    benchmark::DoNotOptimize(ok);
    if (++i == qs.size()) i = 0;
  }
  state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CollisionCheck)->Unit(benchmark::kMicrosecond);

// The same check without the early exit: robotValid and clearOfObjects both always run (the
// worst case, every shape against everything).
void BM_CollisionCheckFull(benchmark::State& state) {
  const Config& c = config();
  const Scene& s = c.scene;
  CollisionWorld world(s, robot(), c.ik);
  const std::vector<JointVector> qs = toolInShelfConfigurations(world, 256, 11);
  const std::vector<Eigen::Vector2d> objects = goalObjects();
  const double margin = c.collision.safety_margin;
  std::size_t i = 0;
  for (auto _ : state) {
    world.setConfiguration(qs[i]);
    const bool a = world.robotValid(margin);
    const bool b = world.clearOfObjects(objects.data(), static_cast<int>(objects.size()), margin);
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    if (++i == qs.size()) i = 0;
  }
}
BENCHMARK(BM_CollisionCheckFull)->Unit(benchmark::kMicrosecond);

template <void (Kinematics::*Fk)(const JointVector&, std::vector<Eigen::Isometry3d>&)>
void linkPosesBenchmark(benchmark::State& state) {
  Kinematics kin(robot(), config().ik);
  std::mt19937_64 rng(3);
  std::vector<JointVector> qs;
  for (int i = 0; i < 256; ++i) qs.push_back(uniformConfiguration(*robot(), rng));
  std::vector<Eigen::Isometry3d> poses;
  std::size_t i = 0;
  for (auto _ : state) {
    (kin.*Fk)(qs[i], poses);
    benchmark::DoNotOptimize(poses.back());
    if (++i == qs.size()) i = 0;
  }
}
void BM_LinkPoses(benchmark::State& state) { linkPosesBenchmark<&Kinematics::linkPoses>(state); }
void BM_LinkPosesReference(benchmark::State& state) { linkPosesBenchmark<&Kinematics::linkPosesReference>(state); }
BENCHMARK(BM_LinkPoses)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinkPosesReference)->Unit(benchmark::kMicrosecond);

void BM_IkSolve(benchmark::State& state) {
  const auto r = robot();
  Kinematics kin(r, config().ik);
  std::mt19937_64 rng(5);
  std::vector<Eigen::Isometry3d> targets;
  std::vector<JointVector> seeds;
  for (int k = 0; k < 256; ++k) {
    targets.push_back(kin.toolPose(uniformConfiguration(*r, rng)));
    seeds.push_back(uniformConfiguration(*r, rng));
  }
  std::size_t i = 0;
  long solved = 0;
  JointVector out;
  for (auto _ : state) {
    solved += kin.solve(targets[i], seeds[i], rng, out);
    benchmark::DoNotOptimize(out.data());
    if (++i == targets.size()) i = 0;
  }
  state.counters["solved_fraction"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_IkSolve)->Unit(benchmark::kMillisecond);

// One IK solve of a grasp target (the grasp generator's case: horizontal approach at a cell,
// yaws cycled), from home then up to 30 random restarts: unreachable targets (far corners at
// +-45 degrees) cost all 31 attempts, so this is the grasp generator's cost per target, not
// one solve.
void BM_IkSolveGraspTargetWithRestarts(benchmark::State& state) {
  const Config& c = config();
  const Scene& s = c.scene;
  CollisionWorld world(s, robot(), c.ik);
  GraspGenerator gen(world, c.grasp, c.collision);
  std::mt19937_64 rng(6);
  std::vector<Eigen::Isometry3d> targets;
  const std::vector<double>& yaws = c.grasp.approach_yaws;
  for (int cell = 0; cell < s.grid.size(); ++cell)
    targets.push_back(gen.toolTarget(s.grid.center(cell), yaws[cell % yaws.size()], 0.0));
  std::size_t i = 0;
  long solved = 0;
  JointVector out;
  for (auto _ : state) {
    const bool ok = world.kinematics().solve(targets[i], robot()->home(), rng, out);
    solved += ok;
    benchmark::DoNotOptimize(ok);
    if (++i == targets.size()) i = 0;
  }
  state.counters["solved_fraction"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_IkSolveGraspTargetWithRestarts)->Unit(benchmark::kMillisecond);

// The SolutionValidator's check of one configuration (its own Bullet world, margin-free,
// contactTest plus GJK/EPA penetration) against the shelf, itself and 12 objects.
void BM_ValidatorConfigurationCheck(benchmark::State& state) {
  const Config& c = config();
  const Scene& s = c.scene;
  CollisionWorld world(s, robot(), c.ik);
  const std::vector<JointVector> qs = toolInShelfConfigurations(world, 256, 11);
  IndependentCollisionCheck check(s, c.grasp, robot(), 12);
  for (int k = 0; k < 12; ++k) check.setObject(k, s.grid.center(s.goal_cells[k]));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::string hit = check.collision(qs[i]);
    benchmark::DoNotOptimize(hit.data());
    if (++i == qs.size()) i = 0;
  }
}
BENCHMARK(BM_ValidatorConfigurationCheck)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
