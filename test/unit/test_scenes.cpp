// Scenes other than the paper's, from their scene files alone: the 16-object goal layout in the
// paper's shelf, and a second, narrower and deeper shelf with its own grid, goals and roadmap.
#include <gtest/gtest.h>

#include <set>

#include "shelf_rearrangement/collision/collision_world.h"
#include "shelf_rearrangement/motion/manipulation_planner.h"
#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/task/buffer_bound.h"
#include "shelf_rearrangement/task/config.h"
#include "shelf_rearrangement/task/planning.h"
#include "shelf_rearrangement/util/units.h"
#include "shelf_rearrangement/validation/solution_validator.h"
#include "small_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

constexpr unsigned kSixteenObjectSeed = 5;

Config sceneConfig(const std::string& file) {
  Config c = loadConfig(packageDirectory() + "/config/" + file);
  c.roadmap.nodes = test::kSmallRoadmapNodes;
  return c;
}

}  // namespace

// Instances of 16 objects are drawn and checked, and PERTS's lower bound on buffers covers all of
// them (in groups of at most BufferBound::kMaxGroup objects); the deepest goals have grasps.
TEST(Scenes, SixteenObjectsAreDrawnAndBounded) {
  const Config c = sceneConfig("shelf_scene_16.yaml");
  const Scene& s = c.scene;
  ASSERT_GE(s.goal_cells.size(), 16u);
  EXPECT_EQ(std::set<int>(s.goal_cells.begin(), s.goal_cells.end()).size(), s.goal_cells.size());
  // The default scene's small roadmap is this scene's too: the goals are not part of it.
  ASSERT_EQ(sourceHash(c.roadmapInputs(), *test::robot()),
            sourceHash(test::smallConfig().roadmapInputs(), *test::robot()));
  const LabeledRoadmap& rm = test::smallRoadmap();
  for (int cell : s.goal_cells) EXPECT_FALSE(rm.cell_grasps[static_cast<std::size_t>(cell)].grasps.empty()) << cell;
  CollisionWorld world(s, test::robot(), c.ik);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Instance inst = generateInstance(s, 16, seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_EQ(inst.size(), 16);
    validateInstance(inst, s);
    ManipulationPlanner oracle(rm, world, c.manipulation(), inst, seed);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    BufferBound bound;
    bound.build(oracle, start, goal, Deadline::never());
    ASSERT_TRUE(bound.available());
    EXPECT_LE(bound.largestGroup(), BufferBound::kMaxGroup);
    EXPECT_EQ(bound.remaining(goal), 0);
    const int lower = bound.remaining(start);
    if (lower > 0 && lower != BufferBound::kUnreachable) {
      EXPECT_NE(bound.optimalBufferMoves(start), 0u);
    }
  }
}

// Sixteen objects end to end: an instance drawn in the large goal layout, planned by PERTS (no
// order of sixteen moves solves it: it needs buffers) and passed by the validator. On the
// default roadmap, the one `rearrange roadmap` caches (built here if the cache is missing, about
// five minutes on two cores): sixteen objects leave the small roadmap's few paths no way through.
TEST(Scenes, SixteenObjectsArePlannedAndValidated) {
  const Config c = loadConfig(packageDirectory() + "/config/shelf_scene_16.yaml");
  RoadmapBuildInfo info;
  LabeledRoadmap rm = loadOrBuildRoadmap(c.roadmapInputs(), test::robot(),
                                         defaultCachePath(c.roadmapInputs(), *test::robot()), false, 0, {}, info);
  RearrangementPlanner planner(c, test::robot(), std::move(rm));
  const Instance inst = generateInstance(c.scene, 16, kSixteenObjectSeed);
  validateInstance(inst, c.scene);
  PlanRequest r;
  r.time_limit = 300;  // a bound for slow builds: a Release build plans it in seconds
  const PlanResult res = planner.plan(inst, r);
  ASSERT_TRUE(res.solved()) << res.message;
  EXPECT_GT(res.stats.buffers, 0);
  EXPECT_EQ(res.stats.actions, 16 + res.stats.buffers);
  const ValidationReport v = validateSolution(c.scene, c.grasp, c.validator, test::robot(), inst, res.solution);
  EXPECT_TRUE(v.valid) << v.message;
}

// The second shelf's grid, goals, grasps and roadmap come from its scene file; an instance in it
// is planned and the plan passes the validator.
TEST(Scenes, ASecondShelfFromItsSceneFileAlone) {
  Config c = sceneConfig("narrow_shelf.yaml");
  // Three grasp yaws of the seven and 100 samples: the roadmap builds in about 6 s instead of 40
  // (and every cell still has a grasp); the shelf, grid and goals stay the file's.
  c.grasp.approach_yaws = {0.0, 15 * kDegToRad, -15 * kDegToRad};
  c.roadmap.nodes = 100;
  const Scene& s = c.scene;
  EXPECT_EQ(s.grid.rows(), 8);
  EXPECT_EQ(s.grid.cols(), 13);
  EXPECT_NE(sourceHash(c.roadmapInputs(), *test::robot()),
            sourceHash(test::smallConfig().roadmapInputs(), *test::robot()));
  RoadmapBuildInfo info;
  LabeledRoadmap rm =
      loadOrBuildRoadmap(c.roadmapInputs(), test::robot(), test::tempPath("narrow_shelf.bin"), false, 0, {}, info);
  ASSERT_EQ(rm.cell_grasps.size(), static_cast<std::size_t>(s.grid.size()));
  for (int cell : s.goal_cells) EXPECT_FALSE(rm.cell_grasps[static_cast<std::size_t>(cell)].grasps.empty()) << cell;
  RearrangementPlanner planner(c, test::robot(), std::move(rm));
  const Instance inst = generateInstance(s, 5, 1);
  validateInstance(inst, s);
  PlanRequest r;
  r.time_limit = 120;
  const PlanResult res = planner.plan(inst, r);
  ASSERT_TRUE(res.solved()) << res.message;
  EXPECT_GE(res.stats.actions, 5);
  const ValidationReport v = validateSolution(s, c.grasp, c.validator, test::robot(), inst, res.solution);
  EXPECT_TRUE(v.valid) << v.message;
}
