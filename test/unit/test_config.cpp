// The shipped configuration (config/shelf_scene.yaml): the text the roadmap cache is keyed on is
// pinned, so that moving settings between structs never invalidates the roadmaps users have
// cached; and every settings struct's C++ defaults are the shipped file's values.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/task/config.h"
#include "test_support.h"

using namespace shelf;

namespace {

// Everything of the fingerprint before the URDF's text, as the shipped config gives it
// (precision 17, Eigen's padded columns). A change here invalidates every cached roadmap: make
// it on purpose, together with the roadmap it belongs to, never as a side effect.
const char* const kShippedFingerprintHead =
    "support 0.5  1.5 1.23 1.0900000000000001                   0 0.41999999999999998;"
    "wall_right                  0.5 0.0050000000000000001                   0.5  1.0900000000000001 "
    "-0.74750000000000005   1.2849999999999999;"
    "wall_left                  0.5 0.0050000000000000001                   0.5 1.0900000000000001 "
    "0.74750000000000005  1.2849999999999999;"
    "wall_back0.0050000000000000001                  1.49                   0.51.3374999999999999"
    "                  0 1.2849999999999999;"
    "ceiling                  0.5                   1.5 0.00500000000000000011.0900000000000001"
    "                  0 1.5375000000000001;"
    "pedestal0.91500000000000004                0.62                0.19                   0"
    "                    0 -0.10000000000000001;"
    "1.03499999999999990.0299999999999999990.257210.059999999999999998 0.89000000000000001 "
    "-0.60499999999999998;"
    "torso_joint_b1,arm_right_joint_1_s,arm_right_joint_2_l,arm_right_joint_3_e,arm_right_joint_4_u,"
    "arm_right_joint_5_r,arm_right_joint_6_b,arm_right_joint_7_t,base_linkee;"
    "0,0.26179938779914941,-0.26179938779914941,0.52359877559829882,-0.52359877559829882,"
    "0.78539816339744828,-0.78539816339744828,0.0299999999999999990.0500000000000000030.011 0 01;"
    "302000.000500000000000000010.0050000000000000001160000.5 0.83999999999999997 -0.60499999999999998"
    "   1.2849999999999999 1.2549999999999999 0.60499999999999998  1.524999999999999913.5"
    "0.0349065850398865910.008726646259971647710.0020.52359877559829882;";
// The hash of the whole text, URDF included, as the shipped config and URDF give it.
constexpr uint64_t kShippedSourceHash = 0x31d9c66d77ac11afull;
constexpr std::size_t kShippedFingerprintSize = 33301;

}  // namespace

TEST(Config, RoadmapFingerprintOfTheShippedConfigIsPinned) {
  const RoadmapInputs inputs = test::config().roadmapInputs();
  const std::string f = roadmapFingerprint(inputs, *test::robot());
  const std::string head = kShippedFingerprintHead;
  EXPECT_EQ(f.substr(0, head.size()), head);
  EXPECT_EQ(f.compare(head.size(), 5, "<?xml"), 0) << "the URDF's text follows the settings";
  EXPECT_EQ(f.size(), kShippedFingerprintSize);
  EXPECT_EQ(sourceHash(inputs, *test::robot()), kShippedSourceHash);
}

// A component built from default-constructed settings behaves as the shipped config makes it
// behave: field by field, the defaults are the file's values (angles converted exactly as the
// readers convert them). RobotSettings has no defaults: all of it belongs to one robot.
TEST(Config, SettingsDefaultsAreTheShippedValues) {
  const Config& c = test::config();

  const IkSettings ik;
  EXPECT_EQ(c.ik.restarts, ik.restarts);
  EXPECT_EQ(c.ik.max_iterations, ik.max_iterations);
  EXPECT_EQ(c.ik.position_tolerance, ik.position_tolerance);
  EXPECT_EQ(c.ik.orientation_tolerance, ik.orientation_tolerance);

  const CollisionSettings collision;
  EXPECT_EQ(c.collision.safety_margin, collision.safety_margin);
  EXPECT_EQ(c.collision.check_step, collision.check_step);
  EXPECT_DOUBLE_EQ(c.collision.max_held_tilt, collision.max_held_tilt);
  EXPECT_DOUBLE_EQ(c.validator.max_held_tilt, c.collision.max_held_tilt);

  const GraspSettings grasp;
  EXPECT_EQ(c.grasp.approach_yaws, grasp.approach_yaws);
  EXPECT_EQ(c.grasp.below_top, grasp.below_top);
  EXPECT_EQ(c.grasp.pregrasp_distance, grasp.pregrasp_distance);
  EXPECT_EQ(c.grasp.lift_height, grasp.lift_height);
  EXPECT_EQ(c.grasp.tool_up_axis, grasp.tool_up_axis);

  const RoadmapSettings roadmap;
  EXPECT_EQ(c.roadmap.nodes, roadmap.nodes);
  EXPECT_EQ(c.roadmap.biased_fraction, roadmap.biased_fraction);
  EXPECT_EQ(c.roadmap.biased_region_min, roadmap.biased_region_min);
  EXPECT_EQ(c.roadmap.biased_region_max, roadmap.biased_region_max);
  EXPECT_EQ(c.roadmap.include_pregrasps, roadmap.include_pregrasps);
  EXPECT_EQ(c.roadmap.k_scale, roadmap.k_scale);
  EXPECT_EQ(c.roadmap.edge_step, roadmap.edge_step);
  EXPECT_EQ(c.roadmap.seed, roadmap.seed);
  EXPECT_EQ(c.roadmap.cache_dir, roadmap.cache_dir);

  const RoadmapQuerySettings query;
  EXPECT_EQ(c.roadmap_query.connect_neighbours, query.connect_neighbours);
  EXPECT_EQ(c.roadmap_query.max_lazy_repairs, query.max_lazy_repairs);

  const MotionSettings motion;
  EXPECT_EQ(c.motion.shortcut_iterations, motion.shortcut_iterations);
  EXPECT_EQ(c.motion.velocity_scale, motion.velocity_scale);
  EXPECT_EQ(c.motion.trajectory_rate, motion.trajectory_rate);
  EXPECT_EQ(c.motion.sampling_samples, motion.sampling_samples);
  EXPECT_EQ(c.motion.sampling_queries_per_move, motion.sampling_queries_per_move);

  const PlannerSettings planner;
  EXPECT_EQ(c.planner.method, planner.method);
  EXPECT_EQ(c.planner.time_limit, planner.time_limit);
  EXPECT_EQ(c.planner.seed, planner.seed);
  EXPECT_EQ(c.planner.perts_max_perturbations, planner.perts_max_perturbations);
  EXPECT_EQ(c.planner.perts_improve_effort, planner.perts_improve_effort);
  EXPECT_EQ(c.planner.perts_model_move_budget, planner.perts_model_move_budget);
  EXPECT_EQ(c.planner.perts_prove_checks, planner.perts_prove_checks);

  const ValidatorSettings validator;
  EXPECT_EQ(c.validator.step, validator.step);
  EXPECT_EQ(c.validator.threads, validator.threads);

  const RobotSettings robot;
  EXPECT_TRUE(robot.urdf_path.empty() && robot.planning_joints.empty() && robot.home.empty() &&
              robot.max_joint_acceleration.empty());
}

// The 16-object scene extends the default one with more goals: everything else, and so the
// roadmap it asks for and that roadmap's cache file, is the default's.
TEST(Config, TheLargeGoalLayoutSharesTheDefaultRoadmap) {
  const Config large = loadConfig(packageDirectory() + "/config/shelf_scene_16.yaml");
  const Config& c = test::config();
  ASSERT_GE(large.scene.goal_cells.size(), 16u);
  for (std::size_t k = 0; k < c.scene.goal_cells.size(); ++k)
    EXPECT_EQ(large.scene.goal_cells[k], c.scene.goal_cells[k]);
  EXPECT_EQ(roadmapFingerprint(large.roadmapInputs(), *test::robot()),
            roadmapFingerprint(c.roadmapInputs(), *test::robot()));
  EXPECT_EQ(defaultCachePath(large.roadmapInputs(), *test::robot()),
            defaultCachePath(c.roadmapInputs(), *test::robot()));
}

// The proof's scene is the default with the proof on: the same roadmap, the same plans.
TEST(Config, TheProofSceneIsTheDefaultWithTheProofOn) {
  const Config prove = loadConfig(packageDirectory() + "/config/prove_optimal.yaml");
  const Config& c = test::config();
  EXPECT_EQ(c.planner.perts_prove_checks, 0);
  EXPECT_GT(prove.planner.perts_prove_checks, 0);
  EXPECT_EQ(prove.scene.goal_cells, c.scene.goal_cells);
  EXPECT_EQ(prove.planner.perts_model_move_budget, c.planner.perts_model_move_budget);
  EXPECT_EQ(roadmapFingerprint(prove.roadmapInputs(), *test::robot()),
            roadmapFingerprint(c.roadmapInputs(), *test::robot()));
}

// A file that extends the shipped scene from another folder still finds the package's URDF (the
// base names it relative to itself), while a path the file writes itself is taken from its own
// folder; the keys of a mapping it does not set stay the base's.
TEST(Config, AnExtendingFileTakesEachRelativePathFromTheFileThatWritesIt) {
  namespace fs = std::filesystem;
  const std::string shipped = defaultScenePath();
  const std::string elsewhere =
      test::writeTemp("extends_shipped.yaml", "extends: " + shipped + "\nplanner:\n  time_limit: 7\n");
  const Config c = loadConfig(elsewhere);
  EXPECT_EQ(c.planner.time_limit, 7.0);
  EXPECT_EQ(c.planner.method, test::config().planner.method);
  EXPECT_EQ(fs::canonical(c.robot.urdf_path), fs::canonical(test::config().robot.urdf_path));
  const std::string own_urdf =
      test::writeTemp("extends_own_urdf.yaml", "extends: " + shipped + "\nrobot:\n  urdf: robot_copy.urdf\n");
  const Config d = loadConfig(own_urdf);
  EXPECT_EQ(fs::path(d.robot.urdf_path), fs::path(test::tempPath("robot_copy.urdf")));
  EXPECT_EQ(d.robot.base_link, test::config().robot.base_link);
  EXPECT_EQ(d.robot.planning_joints, test::config().robot.planning_joints);
}
