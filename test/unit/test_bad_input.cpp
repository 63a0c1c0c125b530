// Every kind of bad input gets one InputError naming the file and the key or object; the
// `rearrange` executable turns it into a non-zero exit without a crash.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/task/solution_io.h"
#include "shelf_rearrangement/util/input_error.h"
#include "test_support.h"

using namespace shelf;

namespace {

// Runs `f`, expecting an InputError whose message contains every one of `parts`.
void expectInputError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown (expected one mentioning '" << parts.front() << "')";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

void loadConfigAndRobot(const std::string& path) { RobotModel::load(loadConfig(path).robot); }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string instanceText(const std::string& objects) { return "objects:\n" + objects; }

// Writes an instance file holding `objects` (YAML list items) and expects loading it to throw an
// InputError naming the file and each of `parts`.
void expectBadInstance(const std::string& name, const std::string& objects, std::vector<std::string> parts) {
  const std::string p = test::writeTemp(name, instanceText(objects));
  parts.insert(parts.begin(), p);
  expectInputError([&] { loadInstance(p, test::scene()); }, parts);
}

}  // namespace

TEST(BadInput, MalformedSceneYaml) {
  const std::string p = test::sceneVariant("malformed.yaml", "  step: 0.06", "  step: [0.06, {");
  expectInputError([&] { loadConfig(p); }, {p, "malformed YAML"});
}

TEST(BadInput, MissingSceneKey) {
  const std::string p = test::sceneVariant("missing_key.yaml", "  surface_z: 1.035\n", "");
  expectInputError([&] { loadConfig(p); }, {p, "shelf.surface_z", "missing"});
}

TEST(BadInput, MistypedSceneValue) {
  const std::string p = test::sceneVariant("mistyped.yaml", "  step: 0.06", "  step: sixty");
  expectInputError([&] { loadConfig(p); }, {p, "grid.step", "sixty"});
}

TEST(BadInput, NegativeModelBudget) {
  const std::string p =
      test::sceneVariant("negative_budget.yaml", "  perts_model_move_budget: 3000", "  perts_model_move_budget: -1");
  expectInputError([&] { loadConfig(p); }, {p, "planner.perts_model_move_budget", "0 or positive"});
}

TEST(BadInput, NegativeProofBudget) {
  const std::string p =
      test::sceneVariant("negative_proof.yaml", "  perts_prove_checks: 0", "  perts_prove_checks: -5");
  expectInputError([&] { loadConfig(p); }, {p, "planner.perts_prove_checks", "0 (no proof) or positive"});
}

TEST(BadInput, NegativeSamplingBudget) {
  const std::string p =
      test::sceneVariant("negative_sampling.yaml", "  sampling_samples: 20000", "  sampling_samples: -5");
  expectInputError([&] { loadConfig(p); }, {p, "motion.sampling_samples", "0 (off) or positive"});
}

TEST(BadInput, NegativeValidatorThreads) {
  const std::string p = test::sceneVariant("negative_threads.yaml", "  threads: 0  #", "  threads: -2  #");
  expectInputError([&] { loadConfig(p); }, {p, "validator.threads", "0 (one per core) or a positive count"});
}

TEST(BadInput, NoGraspPostures) {
  const std::string p = test::sceneVariant("no_postures.yaml", "  postures: 1", "  postures: 0");
  expectInputError([&] { loadConfig(p); }, {p, "grasp.postures", "at least 1"});
}

// A misspelt optional key used to leave its default in place unnoticed; every key no reader asks
// for is an error naming it, and the others are listed.
TEST(BadInput, UnknownSceneKey) {
  const std::string p = test::sceneVariant("typo.yaml", "  max_redraws: 10000", "  max_redraw: 10000\n  tries: 3");
  expectInputError([&] { loadConfig(p); },
                   {p, "start_sampling.max_redraw: unknown key (also unknown: start_sampling.tries)"});
  const std::string q =
      test::sceneVariant("extra.yaml", "center: [1.09, 0.0, 0.42]}", "center: [1.09, 0.0, 0.42], colour: grey}");
  expectInputError([&] { loadConfig(q); }, {q, "shelf.obstacles[0].colour: unknown key"});
}

// In a scene file that extends another, an error names the file the key was written in, and a
// base that is missing, not a file name or part of a cycle is an error of the `extends` key.
TEST(BadInput, ExtendedScenesNameTheFileOfTheKey) {
  const std::string base = test::sceneVariant("base_typo.yaml", "  max_redraws: 10000", "  max_redraw: 10000");
  const std::string mistyped =
      test::writeTemp("derived_mistyped.yaml", "extends: base_typo.yaml\ngrid:\n  step: sixty\n");
  expectInputError([&] { loadConfig(mistyped); }, {mistyped, "grid.step", "sixty"});
  // A value read well but out of range names the file that wrote it, not the one it was laid over.
  const std::string negative =
      test::writeTemp("derived_negative.yaml", "extends: " + defaultScenePath() + "\nplanner:\n  time_limit: -5\n");
  expectInputError([&] { loadConfig(negative); }, {negative, "planner.time_limit", "positive"});
  const std::string derived = test::writeTemp("derived.yaml", "extends: base_typo.yaml\nplanner:\n  time_limit: 5\n");
  expectInputError([&] { loadConfig(derived); }, {base, "start_sampling.max_redraw: unknown key"});
  const std::string typo =
      test::writeTemp("derived_typo.yaml", "extends: " + defaultScenePath() + "\nplaner:\n  time_limit: 5\n");
  expectInputError([&] { loadConfig(typo); }, {typo, "planer: unknown key"});
  const std::string orphan = test::writeTemp("orphan.yaml", "extends: no_such_base.yaml\n");
  expectInputError([&] { loadConfig(orphan); },
                   {orphan, "extends", test::tempPath("no_such_base.yaml"), "cannot open file"});
  const std::string loop = test::writeTemp("loop.yaml", "extends: loop.yaml\n");
  expectInputError([&] { loadConfig(loop); }, {loop, "extends", "8 files deep"});
  const std::string device = test::writeTemp("extends_device.yaml", "extends: /dev/zero\n");
  expectInputError([&] { loadConfig(device); }, {device, "extends", "/dev/zero", "not a regular file"});
  const std::string odd_key =
      test::writeTemp("extends_odd_key.yaml", "extends: " + defaultScenePath() + "\nplanner:\n  [a, b]: 1\n");
  expectInputError([&] { loadConfig(odd_key); }, {odd_key, "planner", "a key that is not a string"});
  const std::string list = test::writeTemp("extends_list.yaml", "extends: [a.yaml, b.yaml]\n");
  expectInputError([&] { loadConfig(list); }, {list, "extends", "expected a file name"});
}

TEST(BadInput, JointAccelerationLimits) {
  const std::string key = "  max_joint_acceleration: [2.26, 2.95, 2.95, 2.95, 2.95, 3.48, 3.48, 6.97]";
  const std::string zero = test::sceneVariant(
      "zero_accel.yaml", key, "  max_joint_acceleration: [2.26, 2.95, 0, 2.95, 2.95, 3.48, 3.48, 6.97]");
  expectInputError([&] { loadConfig(zero); }, {zero, "motion.max_joint_acceleration", "positive"});
  const std::string two = test::sceneVariant("short_accel.yaml", key, "  max_joint_acceleration: [2.26, 2.95]");
  expectInputError([&] { loadConfig(two); }, {two, "motion.max_joint_acceleration", "expected 8 numbers"});
  const std::string rate = test::sceneVariant("zero_rate.yaml", "  trajectory_rate: 50", "  trajectory_rate: 0");
  expectInputError([&] { loadConfig(rate); }, {rate, "motion.trajectory_rate"});
  // One value stands for every joint.
  const Config one = loadConfig(test::sceneVariant("one_accel.yaml", key, "  max_joint_acceleration: 4.5"));
  EXPECT_EQ(one.robot.max_joint_acceleration, std::vector<double>(8, 4.5));
}

// Settings made in code, not read from a file, are checked against the URDF when the robot loads.
TEST(BadInput, RobotSettingsWithoutAPerJointValue) {
  RobotSettings s = test::config().robot;
  s.max_joint_acceleration.pop_back();
  expectInputError([&] { RobotModel::load(s); }, {s.source_file, "motion.max_joint_acceleration", "expected 8"});
  s = test::config().robot;
  s.home.clear();
  expectInputError([&] { RobotModel::load(s); }, {s.source_file, "robot.home", "expected 8"});
}

// rows * cols was multiplied in int: 65536 x 65536 overflowed (undefined; 0 in practice) and
// passed the cell limit.
TEST(BadInput, SceneGridWhoseCellCountOverflowsAnInt) {
  const std::string p = test::sceneVariant("huge_grid.yaml", "  rows: 7                # along x\n  cols: 21 ",
                                           "  rows: 65536\n  cols: 65536 ");
  expectInputError([&] { loadConfig(p); }, {p, "grid.rows", "exceeds"});
}

// A goal cell's row was converted to int before its range was checked: undefined for 1e10.
TEST(BadInput, SceneGoalCellFarOffTheGrid) {
  const std::string p = test::sceneVariant("far_goal.yaml", "    - [0, 0]\n", "    - [0, 1e10]\n");
  expectInputError([&] { loadConfig(p); }, {p, "goals.goal_cells[0]", "not a cell of the grid"});
}

TEST(BadInput, MoreGoalsThanAnInstanceHolds) {
  std::string cells;
  for (int col = 0; col < 17; ++col) cells += "    - [1, " + std::to_string(col) + "]\n";
  const std::string p =
      test::writeTemp("seventeen_goals.yaml", "extends: " + defaultScenePath() + "\ngoals:\n  goal_cells:\n" + cells);
  expectInputError([&] { loadConfig(p); }, {p, "goals.goal_cells", "17 goals, more than the 16 objects"});
}

TEST(BadInput, MistypedInstanceValue) {
  expectBadInstance("inst_mistyped.yaml", "  - {id: 0, start: [1.0, zero], goal: [0.89, -0.605]}\n",
                    {"objects[0]", "start"});
}

TEST(BadInput, MalformedInstanceYaml) {
  const std::string p = test::writeTemp("inst_malformed.yaml", "objects:\n  - {id: 0, start: [1.0, 0.0\n");
  expectInputError([&] { loadInstance(p, test::scene()); }, {p});
}

TEST(BadInput, InstanceMissingKey) {
  expectBadInstance("inst_missing.yaml", "  - {id: 0, start: [1.0, 0.0]}\n", {"objects[0]", "goal", "missing"});
}

TEST(BadInput, ObjectOutsideTheShelf) {
  expectBadInstance("inst_outside.yaml",
                    "  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}\n"
                    "  - {id: 7, start: [1.40, 0.2], goal: [0.89, -0.365]}\n",
                    {"objects[1] (id 7).start", "outside the shelf"});
  // Half outside through a side wall counts too (the cylinder's radius).
  expectBadInstance("inst_outside2.yaml", "  - {id: 0, start: [1.0, 0.73], goal: [0.89, -0.605]}\n",
                    {"objects[0] (id 0).start", "outside"});
}

TEST(BadInput, ObjectsOverlapping) {
  expectBadInstance("inst_overlap.yaml",
                    "  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}\n"
                    "  - {id: 1, start: [1.03, 0.03], goal: [0.89, -0.365]}\n",
                    {"objects[1] (id 1).start", "overlaps object id 0"});
}

TEST(BadInput, GoalOffTheGrid) {
  expectBadInstance("inst_offgrid.yaml", "  - {id: 0, start: [1.0, 0.0], goal: [0.90, -0.605]}\n",
                    {"objects[0] (id 0).goal", "grid"});
}

TEST(BadInput, DuplicateIds) {
  expectBadInstance("inst_dup.yaml",
                    "  - {id: 3, start: [1.0, 0.0], goal: [0.89, -0.605]}\n"
                    "  - {id: 3, start: [1.2, 0.3], goal: [0.89, -0.365]}\n",
                    {"objects[1] (id 3)", "duplicate id"});
}

TEST(BadInput, MissingUrdfFile) {
  const std::string p = test::sceneVariant("no_urdf.yaml", "urdf: ../urdf/robot.urdf", "urdf: /nonexistent/robot.urdf");
  expectInputError([&] { loadConfigAndRobot(p); }, {p, "robot.urdf", "/nonexistent/robot.urdf"});
}

TEST(BadInput, UrdfThatIsNotXml) {
  const std::string urdf = test::writeTemp("not_xml.urdf", "this is <not a robot\n");
  const std::string p = test::sceneVariant("not_xml.yaml", "urdf: ../urdf/robot.urdf", "urdf: " + urdf);
  expectInputError([&] { loadConfigAndRobot(p); }, {urdf, "URDF"});
}

TEST(BadInput, UrdfWithAMeshCollision) {
  std::string text = readFile(packageDirectory() + "/urdf/robot.urdf");
  const std::string box =
      "<collision>\n      <origin xyz=\"-0.0005 0.008 -0.1235\" rpy=\"0 0 0\"/>\n      "
      "<geometry><box size=\"0.137 0.154 0.247\"/></geometry>";
  const auto at = text.find(box);
  ASSERT_NE(at, std::string::npos) << "link_3_e's collision box not found in the URDF";
  text.replace(at, box.size(),
               "<collision>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      "
               "<geometry><mesh filename=\"package://shelf_rearrangement/meshes/link_3_e.stl\"/></geometry>");
  const std::string urdf = test::writeTemp("mesh.urdf", text);
  const std::string p = test::sceneVariant("mesh.yaml", "urdf: ../urdf/robot.urdf", "urdf: " + urdf);
  expectInputError([&] { loadConfigAndRobot(p); }, {urdf, "arm_right_link_3_e", "box, cylinder or sphere"});
}

TEST(BadInput, PlanningJointsNotMatchingTheUrdf) {
  const std::string p = test::sceneVariant("joints.yaml", "arm_right_joint_7_t]", "arm_right_joint_7_x]");
  expectInputError([&] { loadConfigAndRobot(p); }, {p, "robot.planning_joints"});
  const std::string q = test::sceneVariant("joints_short.yaml", ", arm_right_joint_7_t]", "]");
  expectInputError([&] { loadConfigAndRobot(q); }, {q, "robot."});
}

namespace {

// One object and a one-motion plan for it, as files (the plan as `rearrange plan --out` writes it).
struct PlanFiles {
  Instance instance;
  std::string instance_file, plan_file;
};

PlanFiles planFiles() {
  PlanFiles f;
  f.instance_file =
      test::writeTemp("plan_inst.yaml", instanceText("  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}\n"));
  f.instance = loadInstance(f.instance_file, test::scene());
  const JointVector home = test::robot()->home();
  Motion m;
  m.object = 0;
  m.to = static_cast<int16_t>(f.instance.objects[0].goal_cell);
  for (const bool holding : {false, true}) {
    TrajectorySegment seg;
    seg.kind = holding ? TrajectorySegment::Kind::Transfer : TrajectorySegment::Kind::Transit;
    seg.holding = holding;
    seg.waypoints = {home, home};
    m.segments.push_back(seg);
  }
  Solution sol;
  sol.motions.push_back(m);
  f.plan_file = test::tempPath("plan.yaml");
  saveSolution(sol, "CIRS", f.plan_file);
  return f;
}

// The same plan with `hodling` for `holding` (optional, false by default).
std::string misspeltPlan(const PlanFiles& f) {
  std::string text = readFile(f.plan_file);
  const std::string from = "holding: true";
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no held segment in " + f.plan_file);
  text.replace(at, from.size(), "hodling: true");
  return test::writeTemp("plan_typo.yaml", text);
}

}  // namespace

// A saved plan loads back (its `method` key included); `hodling` for `holding` would have
// replayed the transfer with an empty gripper.
TEST(BadInput, UnknownPlanKey) {
  const PlanFiles f = planFiles();
  const Solution back = loadSolution(f.plan_file, f.instance, test::robot()->dof());
  ASSERT_EQ(back.motions.size(), 1u);
  ASSERT_EQ(back.motions[0].segments.size(), 2u);
  EXPECT_TRUE(back.motions[0].segments[1].holding);
  const std::string typo = misspeltPlan(f);
  expectInputError([&] { loadSolution(typo, f.instance, test::robot()->dof()); },
                   {typo, "motions[0].segments[1].hodling: unknown key"});
}

// A move's `to` was narrowed to int16_t unchecked: 65541 became cell 5, a plan silently other
// than the file's.
TEST(BadInput, PlanWithATargetBeyondAnyCell) {
  const std::string p = test::writeTemp("plan_far_target.yaml",
                                        "motions:\n  - {object: 0, from: -1, to: 65541, segments: [{kind: transit, "
                                        "waypoints: [[0, 0, 0, 0, 0, 0, 0, 0]]}]}\n");
  const Instance inst = generateInstance(test::scene(), 3, 1);
  expectInputError([&] { loadSolution(p, inst, test::robot()->dof()); }, {p, "motions[0].to", "a cell"});
}

// ---- The executable ----

namespace {

struct RunResult {
  bool exited = false;
  int status = -1;
  int signal = 0;
  std::string err;
};

std::string rearrangePath() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "";
  buf[n] = 0;
  return (std::filesystem::path(buf).parent_path() / "rearrange").string();
}

RunResult run(const std::string& args) {
  const std::string err = test::tempPath("stderr.txt");
  const std::string cmd = "'" + rearrangePath() + "' " + args + " >/dev/null 2>'" + err + "'";
  const int raw = std::system(cmd.c_str());
  RunResult r;
  // The shell reports a child killed by a signal as exit status 128 + signal.
  if (WIFEXITED(raw)) {
    r.exited = WEXITSTATUS(raw) < 128;
    r.status = WEXITSTATUS(raw);
    if (!r.exited) r.signal = r.status - 128;
  } else if (WIFSIGNALED(raw)) {
    r.signal = WTERMSIG(raw);
  }
  r.err = readFile(err);
  return r;
}

}  // namespace

TEST(BadInput, RearrangeCheckExitsNonZeroNamingTheFile) {
  ASSERT_TRUE(std::filesystem::exists(rearrangePath())) << rearrangePath();
  const std::vector<std::string> bad = {
      test::writeTemp("cli_malformed.yaml", "objects:\n  - {id: 0, start: [1.0, 0.0\n"),
      test::writeTemp("cli_missing.yaml", instanceText("  - {id: 0, start: [1.0, 0.0]}\n")),
      test::writeTemp("cli_mistyped.yaml", instanceText("  - {id: x, start: [1.0, 0.0], goal: [0.89, -0.605]}\n")),
      test::writeTemp("cli_outside.yaml", instanceText("  - {id: 0, start: [0.5, 0.0], goal: [0.89, -0.605]}\n")),
      test::writeTemp("cli_overlap.yaml", instanceText("  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}\n"
                                                       "  - {id: 1, start: [1.0, 0.01], goal: [0.89, -0.365]}\n")),
      test::writeTemp("cli_offgrid.yaml", instanceText("  - {id: 0, start: [1.0, 0.0], goal: [0.91, -0.6]}\n")),
      test::writeTemp("cli_dup.yaml", instanceText("  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}\n"
                                                   "  - {id: 0, start: [1.2, 0.3], goal: [0.89, -0.365]}\n")),
      test::writeTemp("cli_empty.yaml", ""),
      test::writeTemp("cli_binary.yaml", std::string("\x01\x02\xff\xfe{[", 6)),
      test::tempPath("cli_does_not_exist.yaml"),
  };
  for (const std::string& f : bad) {
    const RunResult r = run("check --instance '" + f + "'");
    EXPECT_TRUE(r.exited) << f << ": killed by signal " << r.signal;
    EXPECT_NE(r.status, 0) << f;
    EXPECT_NE(r.err.find(fileName(f)), std::string::npos) << f << ": stderr was: " << r.err;
  }
  // A broken scene (missing URDF) through --scene as well.
  const std::string scene =
      test::sceneVariant("cli_no_urdf.yaml", "urdf: ../urdf/robot.urdf", "urdf: /nonexistent/r.urdf");
  const std::string good =
      test::writeTemp("cli_good.yaml", instanceText("  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}\n"));
  const RunResult r = run("check --scene '" + scene + "' --instance '" + good + "'");
  EXPECT_TRUE(r.exited);
  // `check` may not need the robot; if it loads it, it must fail cleanly naming the scene.
  if (r.status != 0) {
    EXPECT_NE(r.err.find(fileName(scene)), std::string::npos) << r.err;
  }
  // The good instance passes.
  const RunResult ok = run("check --instance '" + good + "'");
  EXPECT_TRUE(ok.exited);
  EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST(BadInput, RearrangeValidateRejectsAnUnknownPlanKey) {
  const PlanFiles f = planFiles();
  const std::string typo = misspeltPlan(f);
  const RunResult r = run("validate --instance '" + f.instance_file + "' --plan '" + typo + "'");
  EXPECT_TRUE(r.exited) << "killed by signal " << r.signal;
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(fileName(typo)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("motions[0].segments[1].hodling: unknown key"), std::string::npos) << r.err;
}

// ---- The files in test/data/bad_instances: each names what its error must mention ----

namespace {

std::vector<std::pair<std::string, std::string>> badInstanceFiles() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SHELF_TEST_DATA_DIR) + "/bad_instances")) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    out.emplace_back(e.path().string(), first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : std::string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(BadInput, EveryBadInstanceFileGetsOneClearError) {
  const auto files = badInstanceFiles();
  ASSERT_GE(files.size(), 10u);
  for (const auto& [path, expect] : files) {
    SCOPED_TRACE(path);
    ASSERT_FALSE(expect.empty()) << "first line must be '# expect: ...'";
    expectInputError([&] { loadInstance(path, test::scene()); }, {path, expect});
  }
}

TEST(BadInput, RearrangeCheckRejectsEveryBadInstanceFile) {
  for (const auto& [path, expect] : badInstanceFiles()) {
    const RunResult r = run("check --instance '" + path + "'");
    EXPECT_TRUE(r.exited) << path << ": killed by signal " << r.signal;
    EXPECT_EQ(r.status, 1) << path << ": " << r.err;
    EXPECT_NE(r.err.find(fileName(path)), std::string::npos) << path << ": stderr was: " << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << path << ": stderr was: " << r.err;
    // One clear error: a single line, no stack trace or core dump message.
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
  }
}

TEST(BadInput, BrokenUrdfFilesFromTestData) {
  for (const std::string name : {"not_xml.urdf", "no_links.urdf"}) {
    const std::string urdf = std::string(SHELF_TEST_DATA_DIR) + "/bad_urdf/" + name;
    const std::string p = test::sceneVariant("data_" + name + ".yaml", "urdf: ../urdf/robot.urdf", "urdf: " + urdf);
    expectInputError([&] { loadConfigAndRobot(p); }, {urdf});
  }
}

// ---- The roadmap cache: a damaged or crafted file is refused with a reason, never trusted ----

namespace {

// The smallest roadmap that loads: two nodes joined by one edge, a cell with one grasp (whose
// pre-grasp is node 1) and a cell with none.
LabeledRoadmap tinyRoadmap() {
  const int dof = test::robot()->dof();
  LabeledRoadmap rm;
  rm.dof = dof;
  rm.configs.assign(2 * static_cast<std::size_t>(dof), 0.5);
  rm.offsets = {0, 1, 2};
  rm.targets = {1, 0};
  rm.edge_of = {0, 0};
  rm.edge_length = {1.0f};
  rm.holdable = {1};
  rm.edges = {{0, 1}};
  rm.transit.resize(1);
  rm.transfer.resize(1);
  Grasp g;
  g.q_grasp = g.q_lifted = g.q_pregrasp = JointVector::Constant(dof, 0.5);
  rm.cell_grasps.resize(2);
  rm.cell_grasps[0].grasps = {g};
  rm.pregrasp_node = {{1}, {}};
  rm.indexHalfEdges();
  return rm;
}

// Saves `rm` (a valid header and checksum) and loads it back; `why` says why not.
bool saveAndLoad(const LabeledRoadmap& rm, std::string& why) {
  const std::string path = test::tempPath("crafted.bin");
  saveRoadmap(rm, 7, path);
  LabeledRoadmap out;
  return loadRoadmap(path, 7, rm.dof, out, why);
}

}  // namespace

// An empty list in the payload (the cell without grasps) was copied with memcpy from a null
// pointer, undefined even for 0 bytes (UBSan, found by fuzzing the cache reader).
TEST(BadInput, RoadmapCacheWithEmptyListsLoads) {
  std::string why;
  EXPECT_TRUE(saveAndLoad(tinyRoadmap(), why)) << why;
}

// A payload size in the header far beyond the file's bytes was allocated before reading
// (AddressSanitizer: requested allocation size exceeds the maximum; found by fuzzing).
TEST(BadInput, RoadmapCacheWithAHugePayloadSizeIsRefused) {
  const std::string path = test::tempPath("huge_size.bin");
  saveRoadmap(tinyRoadmap(), 7, path);
  std::string bytes = readFile(path);
  const uint64_t size = 0x2300000000000ull;  // the fuzzer's; the size field follows magic, version and hash
  bytes.replace(20, sizeof size, reinterpret_cast<const char*>(&size), sizeof size);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  LabeledRoadmap out;
  std::string why;
  EXPECT_FALSE(loadRoadmap(path, 7, test::robot()->dof(), out, why));
  EXPECT_NE(why.find("truncated"), std::string::npos) << why;
}

// A cell count read from the payload was used to size the cell lists before any cell was read
// (out-of-memory and timeouts under the fuzzer): now at most kMaxCells.
TEST(BadInput, RoadmapCacheWithMoreCellsThanAGridIsRefused) {
  LabeledRoadmap rm = tinyRoadmap();
  rm.cell_grasps.resize(kMaxCells + 1);
  rm.pregrasp_node.resize(kMaxCells + 1);
  std::string why;
  EXPECT_FALSE(saveAndLoad(rm, why));
  EXPECT_NE(why.find("more cells"), std::string::npos) << why;
}

// Indices the search follows without a check were taken from the file as they were; the fuzzer
// found an edge to a node the roadmap does not have. Each damage below, saved with a valid
// checksum, is refused with its reason.
TEST(BadInput, RoadmapCacheWithIndicesOutOfRangeIsRefused) {
  const std::vector<std::pair<std::string, std::function<void(LabeledRoadmap&)>>> damages = {
      {"edge to a missing node", [](LabeledRoadmap& rm) { rm.edges[0].second = 2; }},
      {"edge to a missing node", [](LabeledRoadmap& rm) { rm.targets[1] = -1; }},
      {"decreasing offsets",
       [](LabeledRoadmap& rm) {
         rm.offsets = {0, 3, 2};
       }},
      {"inconsistent sizes", [](LabeledRoadmap& rm) { rm.edge_length.clear(); }},
      {"inconsistent sizes", [](LabeledRoadmap& rm) { rm.holdable.push_back(1); }},
      {"home node missing", [](LabeledRoadmap& rm) { rm.home_node = 2; }},
      {"pre-grasp of a missing node", [](LabeledRoadmap& rm) { rm.pregrasp_node[0] = {5}; }},
      {"pre-grasp of a missing node", [](LabeledRoadmap& rm) { rm.pregrasp_node[0].clear(); }},
      {"grasp of another dof",
       [](LabeledRoadmap& rm) { rm.cell_grasps[0].grasps[0].q_pregrasp = JointVector::Zero(3); }},
      {"grasp of another dof", [](LabeledRoadmap& rm) { rm.cell_grasps[0].grasps[0].q_lifted = JointVector::Zero(3); }},
  };
  for (const auto& [reason, damage] : damages) {
    LabeledRoadmap rm = tinyRoadmap();
    damage(rm);
    std::string why;
    EXPECT_FALSE(saveAndLoad(rm, why)) << reason;
    EXPECT_NE(why.find("damaged (" + reason + ")"), std::string::npos) << why;
  }
}
