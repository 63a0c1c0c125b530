// The sampling path planner the thorough moves fall back on (RRT-Connect, exact checks), on the
// small roadmap (300 nodes): it answers queries into the shelf that the sparse roadmap cannot,
// its paths pass a replay at the check step against shelf, arm, held object and objects, the
// same seed gives the same paths, and an end in collision fails at once.
#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <set>

#include "shelf_rearrangement/collision/collision_world.h"
#include "shelf_rearrangement/motion/sampling_path_planner.h"
#include "shelf_rearrangement/roadmap/roadmap_planner.h"
#include "shelf_rearrangement/util/interpolation.h"
#include "small_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

// One query among objects on cells, alternately: from home to a pre-grasp of a grasp at a cell,
// empty-handed; and holding, from that pre-grasp to the pre-grasp of a grasp at another cell (a
// transfer: at home a held object would be far from upright). Objects on random cells clear of
// the grasps.
struct ShelfQuery {
  std::vector<Eigen::Vector2d> xy;
  SceneObjects objects;
  JointVector from, to;
  bool holding = false;
};

std::vector<ShelfQuery> shelfQueries(const Scene& s, const LabeledRoadmap& rm, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick_cell(0, s.grid.size() - 1);
  std::vector<ShelfQuery> out;
  const Grasp* picked = nullptr;  // the grasp the last transit query went to, at picked_cell
  int picked_cell = -1;
  CellMask picked_cells;
  while (static_cast<int>(out.size()) < count) {
    const int cell = pick_cell(rng);
    const PositionGrasps& grasps = rm.cell_grasps[static_cast<std::size_t>(cell)];
    if (grasps.grasps.empty()) continue;
    const Grasp& g = grasps.grasps[rng() % grasps.grasps.size()];
    ShelfQuery q;
    q.holding = out.size() % 2 == 1;
    const CellMask own = g.allCells() | g.holding_cells | CellMask().set(cell);
    if (q.holding && cell == picked_cell) continue;
    const CellMask keep_clear = own | (q.holding ? picked_cells : CellMask());
    std::set<int> cells;
    while (cells.size() < 8) {
      const int c = pick_cell(rng);
      if (!keep_clear.test(c)) cells.insert(c);
    }
    for (int c : cells) {
      q.xy.push_back(s.grid.center(c));
      q.objects.occupied.set(c);
    }
    q.from = q.holding ? picked->q_pregrasp : rm.nodeConfig(rm.home_node);
    q.to = g.q_pregrasp;
    if (!q.holding) {
      picked = &g;
      picked_cell = cell;
      picked_cells = own;
    }
    out.push_back(std::move(q));
  }
  for (ShelfQuery& q : out) q.objects = {q.xy.data(), static_cast<int>(q.xy.size()), q.objects.occupied, 0};
  return out;
}

// Every step of the path at the check step: within the joint limits and clear of shelf, arm
// (with the held object) and the objects, by the collision world directly.
bool replayValid(CollisionWorld& world, const std::vector<JointVector>& path, const ShelfQuery& q) {
  const CollisionSettings& s = test::config().collision;
  const RobotModel& robot = world.kinematics().robot();
  const HeldObject held = test::heldObject();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = interpolationSegments(path[i], path[i + 1], s.check_step);
    for (int k = 0; k <= n; ++k) {
      const JointVector c = path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n);
      if ((c - robot.lower()).minCoeff() < 0 || (robot.upper() - c).minCoeff() < 0) return false;
      world.setConfiguration(c, q.holding ? &held : nullptr);
      if (!world.valid(q.xy.data(), static_cast<int>(q.xy.size()), s.safety_margin, s.max_held_tilt)) return false;
    }
  }
  return true;
}

}  // namespace

TEST(SamplingPlanner, AnswersShelfQueriesTheSmallRoadmapCannot) {
  const Config& c = test::smallConfig();
  const Scene& s = c.scene;
  const LabeledRoadmap& rm = test::smallRoadmap();
  CollisionWorld world(s, test::robot(), c.ik), replay_world(s, test::robot(), c.ik);
  RoadmapPlanner roadmap(rm, world, c.roadmap_query, c.collision, test::heldObject());
  SamplingPathPlanner sampling(roadmap.checker(), 5), same_seed(roadmap.checker(), 5);
  constexpr int kQueries = 16;
  constexpr long kSamples = 20000;
  int roadmap_solved = 0, sampling_solved = 0, sampling_only = 0;
  for (const ShelfQuery& q : shelfQueries(s, rm, kQueries, 11)) {
    const MotionMode mode = q.holding ? MotionMode::Transfer : MotionMode::Transit;
    std::vector<JointVector> path, again;
    const bool by_roadmap = roadmap.query(q.from, q.to, q.objects, mode, Deadline::in(30), path);
    const bool by_sampling = sampling.plan(q.from, q.to, q.objects, q.holding, kSamples, Deadline::in(60), path);
    roadmap_solved += by_roadmap;
    sampling_solved += by_sampling;
    sampling_only += by_sampling && !by_roadmap;
    EXPECT_EQ(same_seed.plan(q.from, q.to, q.objects, q.holding, kSamples, Deadline::in(60), again), by_sampling);
    if (!by_sampling) continue;
    EXPECT_EQ(path, again) << "the same seed gave another path";
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front(), q.from);
    EXPECT_EQ(path.back(), q.to);
    EXPECT_TRUE(replayValid(replay_world, path, q)) << "a sampled path collides or leaves the joint limits";
  }
  std::cout << "[sampling] of " << kQueries << " queries into the shelf: roadmap (300 nodes) " << roadmap_solved
            << ", sampling planner " << sampling_solved << ", sampling planner only " << sampling_only << "\n";
  EXPECT_EQ(sampling.queries(), kQueries);
  EXPECT_EQ(sampling.solved(), sampling_solved);
  EXPECT_GT(sampling_only, 0);  // the test exercises what the roadmap misses
}

TEST(SamplingPlanner, EndInCollisionFailsAtOnce) {
  const Config& c = test::smallConfig();
  const Scene& s = c.scene;
  const LabeledRoadmap& rm = test::smallRoadmap();
  CollisionWorld world(s, test::robot(), c.ik);
  RoadmapPlanner roadmap(rm, world, c.roadmap_query, c.collision, test::heldObject());
  SamplingPathPlanner sampling(roadmap.checker(), 1);
  ShelfQuery q = shelfQueries(s, rm, 1, 3).front();
  // An object inside the gripper's palm at the pre-grasp (8 cm behind the tool point, along the
  // approach): the goal collides.
  world.setConfiguration(q.to);
  q.xy.push_back((world.toolPose() * Eigen::Vector3d(0, 0, -0.08)).head<2>());
  q.objects.xy = q.xy.data();
  q.objects.count = static_cast<int>(q.xy.size());
  const long checks_before = roadmap.counters().collision_checks;
  std::vector<JointVector> path;
  // No deadline to speak of and a large budget: a planner that waited for a valid goal, or
  // sampled on, would not come back with so few checks.
  EXPECT_FALSE(sampling.plan(q.from, q.to, q.objects, q.holding, 1000000, Deadline::in(3600), path));
  EXPECT_LE(roadmap.counters().collision_checks - checks_before, 2);
}
