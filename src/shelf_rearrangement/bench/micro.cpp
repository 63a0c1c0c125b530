#include "shelf_rearrangement/bench/micro.h"
#include "shelf_rearrangement/bench/statistics.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "shelf_rearrangement/motion/manipulation_planner.h"
#include "shelf_rearrangement/task/buffer_bound.h"

namespace shelf {
namespace {

using Clock = std::chrono::steady_clock;
// A query without a path makes the non-labeled search check every edge it can reach; bound it.
constexpr double kQuerySeconds = 5.0;
constexpr int kBoundSamples = 10;

double micros(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::micro>(b - a).count(); }

Arrangement randomArrangement(const Instance& inst, std::mt19937_64& rng) {
  Arrangement a = Arrangement::start(inst);
  for (int k = 0; k < inst.size(); ++k)
    if (rng() & 1) a.where[k] = static_cast<int16_t>(inst.objects[k].goal_cell);
  return a;
}

}  // namespace

std::map<std::string, double> runMicroBenchmarks(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                                 const LabeledRoadmap& roadmap, int samples, unsigned seed) {
  const Scene& scene = setup.scene;
  std::mt19937_64 rng(seed);
  CollisionWorld world(scene, robot, setup.ik);
  RoadmapPlanner planner(roadmap, world, setup.roadmap_query, setup.collision, standardHeldObject(scene, setup.grasp));
  std::vector<int> pregrasps;
  for (const auto& cell : roadmap.pregrasp_node)
    for (int v : cell)
      if (v >= 0) pregrasps.push_back(v);
  std::vector<double> labeled, labeled_search, nonlabeled, checks, ik, moves, bound_build;
  int labeled_found = 0, nonlabeled_found = 0, agree = 0, moved = 0;
  std::vector<JointVector> path;
  for (int i = 0; i < samples; ++i) {
    const Instance inst = generateInstance(scene, std::min<int>(12, scene.goal_cells.size()), seed + i);
    const Arrangement a = randomArrangement(inst, rng);
    // As a plan's queries see them: off-grid objects named, the rest by their cells.
    std::vector<Eigen::Vector2d> starts;
    for (const ObjectSpec& o : inst.objects) starts.push_back(o.start);
    planner.setOffGridObjects(starts);
    std::array<Eigen::Vector2d, kMaxObjects> xy;
    const SceneObjects objects = objectsOf(scene, inst, a, -1, xy);
    const int n = objects.count;
    // Ends clear of the objects (drawn again, a bounded number of times): a query from inside
    // an object fails before any search.
    const auto clearPregrasp = [&] {
      JointVector q = roadmap.nodeConfig(pregrasps[rng() % pregrasps.size()]);
      for (int tries = 0; tries < 1000 && !planner.configurationValid(q, objects, false, RoadmapPlanner::Statics::All);
           ++tries)
        q = roadmap.nodeConfig(pregrasps[rng() % pregrasps.size()]);
      return q;
    };
    const JointVector from = clearPregrasp(), to = clearPregrasp();
    // The same query with and without labels.
    planner.setLabeled(true);
    const double searched = planner.counters().search_seconds;
    auto t0 = Clock::now();
    const bool found_labeled = planner.query(from, to, objects, MotionMode::Transit, Deadline::in(kQuerySeconds), path);
    auto t1 = Clock::now();
    labeled_search.push_back(1e6 * (planner.counters().search_seconds - searched));
    planner.setLabeled(false);
    const bool found_nonlabeled =
        planner.query(from, to, objects, MotionMode::Transit, Deadline::in(kQuerySeconds), path);
    auto t2 = Clock::now();
    labeled.push_back(micros(t0, t1));
    nonlabeled.push_back(micros(t1, t2));
    labeled_found += found_labeled;
    nonlabeled_found += found_nonlabeled;
    agree += found_labeled == found_nonlabeled;

    // One exact check of a configuration against shelf, itself and the 12 objects.
    const JointVector q = roadmap.nodeConfig(static_cast<int>(rng() % roadmap.nodeCount()));
    t0 = Clock::now();
    world.setConfiguration(q);
    volatile bool ok = world.valid(xy.data(), n, setup.collision.safety_margin);
    (void)ok;
    checks.push_back(micros(t0, Clock::now()));

    // One IK solve of a reachable pose from a random seed.
    const Eigen::Isometry3d target = world.kinematics().toolPose(q);
    const JointVector ik_seed = uniformConfiguration(*robot, rng);
    JointVector solution;
    t0 = Clock::now();
    world.kinematics().solve(target, ik_seed, rng, solution);
    ik.push_back(micros(t0, Clock::now()));

    // One complete pick-and-place of an object not yet at its goal.
    int object = -1;
    for (int k = 0; k < inst.size() && object < 0; ++k)
      if (a.where[k] == Arrangement::kAtStart) object = k;
    if (object >= 0) {
      ManipulationPlanner mp(roadmap, world, setup.manipulation(), inst, seed + i);
      Motion motion;
      // Start grasps are made once per instance by the planner; time the move itself.
      mp.graspsAt(object, Arrangement::kAtStart);
      t0 = Clock::now();
      moved += mp.move(a, object, static_cast<int16_t>(inst.objects[object].goal_cell), mp.home(), Deadline::in(10.0),
                       motion);
      moves.push_back(micros(t0, Clock::now()) / 1000.0);
    }

    // The lower bound on buffers PERTS builds once per instance (its exact checks of every grasp
    // against every other start, and the table), on the first few instances only.
    if (i < kBoundSamples) {
      ManipulationPlanner mp(roadmap, world, setup.manipulation(), inst, seed + i);
      for (int k = 0; k < inst.size(); ++k) mp.graspsAt(k, Arrangement::kAtStart);  // made by the planner first
      BufferBound bound;
      t0 = Clock::now();
      bound.build(mp, Arrangement::start(inst), Arrangement::goal(inst), Deadline::never());
      bound_build.push_back(micros(t0, Clock::now()) / 1000.0);
    }
  }
  const double ln = median(labeled), nl = median(nonlabeled);
  return {{"samples", static_cast<double>(samples)},
          {"astar_labeled_us_median", ln},
          {"astar_labeled_search_us_median", median(labeled_search)},
          {"astar_nonlabeled_us_median", nl},
          {"astar_nonlabeled_over_labeled", ln > 0 ? nl / ln : 0.0},
          {"astar_labeled_found_fraction", static_cast<double>(labeled_found) / samples},
          {"astar_nonlabeled_found_fraction", static_cast<double>(nonlabeled_found) / samples},
          {"astar_modes_agree_fraction", static_cast<double>(agree) / samples},
          {"collision_check_us_median", median(checks)},
          {"ik_us_median", median(ik)},
          {"move_ms_median", median(moves)},
          {"move_success_fraction", moves.empty() ? 0.0 : static_cast<double>(moved) / moves.size()},
          {"buffer_bound_ms_median", median(bound_build)}};
}

}  // namespace shelf
