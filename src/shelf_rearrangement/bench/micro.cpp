#include "shelf_rearrangement/bench/micro.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <random>

#include "shelf_rearrangement/bench/statistics.h"
#include "shelf_rearrangement/motion/manipulation_planner.h"
#include "shelf_rearrangement/task/buffer_bound.h"

namespace shelf {
namespace {

using Clock = std::chrono::steady_clock;
// A query without a path makes the non-labeled search check every edge it can reach; bound it.
constexpr double kQuerySeconds = 5.0;
constexpr int kBoundSamples = 10;
constexpr int kLoadSamples = 5;

double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

Arrangement randomArrangement(const Instance& inst, std::mt19937_64& rng) {
  Arrangement a = Arrangement::start(inst);
  for (int k = 0; k < inst.size(); ++k)
    if (rng() & 1) a.where[k] = static_cast<int16_t>(inst.objects[k].goal_cell);
  return a;
}

// A roadmap pre-grasp node and the cell it is a pre-grasp of.
struct Pregrasp {
  int node, cell;
};

// What each benchmark measured, over all samples.
struct MicroSamples {
  std::vector<double> labeled, labeled_search, nonlabeled, checks, ik, moves, bound_build, straight, straight_clear,
      loads;
  int labeled_found = 0, nonlabeled_found = 0, agree = 0, moved = 0;
};

// The same A* query with and without labels, between two pre-grasps clear of the objects.
void timeQueries(const LabeledRoadmap& roadmap, RoadmapPlanner& planner, const std::vector<Pregrasp>& pregrasps,
                 const SceneObjects& objects, std::mt19937_64& rng, std::vector<JointVector>& path, MicroSamples& out) {
  // Ends clear of the objects (drawn again, a bounded number of times): a query from inside
  // an object fails before any search.
  const auto clearPregrasp = [&] {
    JointVector q = roadmap.nodeConfig(pregrasps[rng() % pregrasps.size()].node);
    for (int tries = 0; tries < 1000 && !planner.configurationValid(q, objects, false, RoadmapPlanner::Statics::All);
         ++tries)
      q = roadmap.nodeConfig(pregrasps[rng() % pregrasps.size()].node);
    return q;
  };
  const JointVector from = clearPregrasp(), to = clearPregrasp();
  planner.setLabeled(true);
  const double searched = planner.counters().search_seconds;
  const auto t0 = Clock::now();
  const bool found_labeled = planner.query(from, to, objects, MotionMode::Transit, Deadline::in(kQuerySeconds), path);
  const auto t1 = Clock::now();
  out.labeled_search.push_back(1e6 * (planner.counters().search_seconds - searched));
  planner.setLabeled(false);
  const bool found_nonlabeled =
      planner.query(from, to, objects, MotionMode::Transit, Deadline::in(kQuerySeconds), path);
  const auto t2 = Clock::now();
  out.labeled.push_back(micros(t0, t1));
  out.nonlabeled.push_back(micros(t1, t2));
  out.labeled_found += found_labeled;
  out.nonlabeled_found += found_nonlabeled;
  out.agree += found_labeled == found_nonlabeled;
}

// One exact check of a roadmap configuration against shelf, itself and the objects at xy, and
// one IK solve of its tool pose from a random seed.
void timeCheckAndIk(const CollisionSettings& collision, const RobotModel& robot, const LabeledRoadmap& roadmap,
                    CollisionWorld& world, const Eigen::Vector2d* xy, int n, std::mt19937_64& rng, MicroSamples& out) {
  const JointVector q = roadmap.nodeConfig(static_cast<int>(rng() % roadmap.nodeCount()));
  auto t0 = Clock::now();
  world.setConfiguration(q);
  volatile bool ok = world.valid(xy, n, collision.safety_margin, collision.max_held_tilt);
  (void)ok;
  out.checks.push_back(micros(t0, Clock::now()));

  const Eigen::Isometry3d target = world.kinematics().toolPose(q);
  const JointVector ik_seed = uniformConfiguration(robot, rng);
  JointVector solution;
  t0 = Clock::now();
  world.kinematics().solve(target, ik_seed, rng, solution);
  out.ik.push_back(micros(t0, Clock::now()));
}

// One exact check of the straight motion between the pre-grasps of two cells at least half the
// shelf's width apart: the longest straight motions the queries' joins and shortcuts ask about.
// Timed with the arrangement's objects standing (most fail early), and with none standing, where
// the motions that pass have had every waypoint checked.
void timeStraightMotion(const CellGrid& grid, const LabeledRoadmap& roadmap, MotionChecker& checker,
                        const std::vector<Pregrasp>& pregrasps, const StandingObjects& objects, std::mt19937_64& rng,
                        MicroSamples& out) {
  const Pregrasp& a = pregrasps[rng() % pregrasps.size()];
  Pregrasp b = pregrasps[rng() % pregrasps.size()];
  for (int tries = 0; tries < 1000 && 2 * std::abs(grid.colOf(a.cell) - grid.colOf(b.cell)) < grid.cols(); ++tries)
    b = pregrasps[rng() % pregrasps.size()];
  const JointVector from = roadmap.nodeConfig(a.node), to = roadmap.nodeConfig(b.node);
  auto t0 = Clock::now();
  checker.segmentValid(from, to, objects, false, MotionChecker::Statics::All);
  out.straight.push_back(micros(t0, Clock::now()));
  t0 = Clock::now();
  const bool clear = checker.segmentValid(from, to, StandingObjects{}, false, MotionChecker::Statics::All);
  if (clear) out.straight_clear.push_back(micros(t0, Clock::now()));
}

// One complete pick-and-place of an object not yet at its goal (none: nothing measured).
void timeMove(const LabeledRoadmap& roadmap, CollisionWorld& world, const ManipulationSettings& settings,
              const Instance& inst, const Arrangement& a, unsigned seed, MicroSamples& out) {
  int object = -1;
  for (int k = 0; k < inst.size() && object < 0; ++k)
    if (a.where[k] == Arrangement::kAtStart) object = k;
  if (object < 0) return;
  ManipulationPlanner mp(roadmap, world, settings, inst, seed);
  Motion motion;
  // Start grasps are made once per instance by the planner; time the move itself.
  mp.graspsAt(object, Arrangement::kAtStart);
  const auto t0 = Clock::now();
  out.moved +=
      mp.move(a, object, static_cast<int16_t>(inst.objects[object].goal_cell), mp.home(), Deadline::in(10.0), motion);
  out.moves.push_back(micros(t0, Clock::now()) / 1000.0);
}

// The lower bound on buffers PERTS builds once per instance (its exact checks of every grasp
// against every other start, and the table).
void timeBufferBound(const LabeledRoadmap& roadmap, CollisionWorld& world, const ManipulationSettings& settings,
                     const Instance& inst, unsigned seed, MicroSamples& out) {
  ManipulationPlanner mp(roadmap, world, settings, inst, seed);
  for (int k = 0; k < inst.size(); ++k) mp.graspsAt(k, Arrangement::kAtStart);  // made by the planner first
  BufferBound bound;
  const auto t0 = Clock::now();
  bound.build(mp, Arrangement::start(inst), Arrangement::goal(inst), Deadline::never());
  out.bound_build.push_back(micros(t0, Clock::now()) / 1000.0);
}

// The cache file loaded as a planner loads it (none when it does not load: no figure then).
std::vector<double> timeCacheLoads(const Config& setup, const RobotModel& robot, const std::string& cache_path) {
  const uint64_t hash = sourceHash(setup.roadmapInputs(), robot);
  std::vector<double> ms;
  for (int i = 0; i < kLoadSamples; ++i) {
    LabeledRoadmap loaded;
    std::string why;
    const auto t0 = Clock::now();
    if (!loadRoadmap(cache_path, hash, robot.dof(), loaded, why)) return {};
    ms.push_back(micros(t0, Clock::now()) / 1000.0);
  }
  return ms;
}

std::map<std::string, double> medians(const MicroSamples& m, int samples) {
  const double ln = median(m.labeled), nl = median(m.nonlabeled);
  std::map<std::string, double> out{
      {"samples", static_cast<double>(samples)},
      {"astar_labeled_us_median", ln},
      {"astar_labeled_search_us_median", median(m.labeled_search)},
      {"astar_nonlabeled_us_median", nl},
      {"astar_nonlabeled_over_labeled", ln > 0 ? nl / ln : 0.0},
      {"astar_labeled_found_fraction", static_cast<double>(m.labeled_found) / samples},
      {"astar_nonlabeled_found_fraction", static_cast<double>(m.nonlabeled_found) / samples},
      {"astar_modes_agree_fraction", static_cast<double>(m.agree) / samples},
      {"collision_check_us_median", median(m.checks)},
      {"ik_us_median", median(m.ik)},
      {"move_ms_median", median(m.moves)},
      {"move_success_fraction", m.moves.empty() ? 0.0 : static_cast<double>(m.moved) / m.moves.size()},
      {"buffer_bound_ms_median", median(m.bound_build)},
      {"straight_motion_check_us_median", median(m.straight)},
      {"straight_motion_clear_check_us_median", median(m.straight_clear)},
      {"straight_motion_clear_fraction", static_cast<double>(m.straight_clear.size()) / samples}};
  if (!m.loads.empty()) out["roadmap_load_ms_median"] = median(m.loads);
  return out;
}

}  // namespace

std::map<std::string, double> runMicroBenchmarks(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                                 const LabeledRoadmap& roadmap, const std::string& cache_path,
                                                 int samples, unsigned seed, int objects) {
  const Scene& scene = setup.scene;
  std::mt19937_64 rng(seed);
  CollisionWorld world(scene, robot, setup.ik);
  RoadmapPlanner planner(roadmap, world, setup.roadmap_query, setup.collision, standardHeldObject(scene, setup.grasp));
  MotionChecker checker(world, setup.collision, standardHeldObject(scene, setup.grasp));
  std::vector<Pregrasp> pregrasps;
  for (int cell = 0; cell < static_cast<int>(roadmap.pregrasp_node.size()); ++cell)
    for (int v : roadmap.pregrasp_node[cell])
      if (v >= 0) pregrasps.push_back({v, cell});
  MicroSamples out;
  out.loads = timeCacheLoads(setup, *robot, cache_path);
  std::vector<JointVector> path;
  for (int i = 0; i < samples; ++i) {
    const Instance inst = generateInstance(scene, objects, seed + i);
    const Arrangement a = randomArrangement(inst, rng);
    // As a plan's queries see them: off-grid objects named, the rest by their cells.
    std::vector<Eigen::Vector2d> starts;
    for (const ObjectSpec& o : inst.objects) starts.push_back(o.start);
    planner.setOffGridObjects(starts);
    std::array<Eigen::Vector2d, kMaxObjects> xy;
    const SceneObjects objects = objectsOf(scene, inst, a, -1, xy);
    timeQueries(roadmap, planner, pregrasps, objects, rng, path, out);
    timeCheckAndIk(setup.collision, *robot, roadmap, world, xy.data(), objects.count, rng, out);
    timeStraightMotion(scene.grid, roadmap, checker, pregrasps, objects, rng, out);
    timeMove(roadmap, world, setup.manipulation(), inst, a, seed + i, out);
    // On the first few instances only.
    if (i < kBoundSamples) timeBufferBound(roadmap, world, setup.manipulation(), inst, seed + i, out);
  }
  return medians(out, samples);
}

}  // namespace shelf
