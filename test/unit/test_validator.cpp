// The independent SolutionValidator on plans built by hand from grasps (no motion planner): one
// object picked at its cell and put back, with straight transits from home; and on real plans
// of the small roadmap broken by hand where the arm meets the object being moved.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <tuple>

#include "shelf_rearrangement/collision/collision_world.h"
#include "shelf_rearrangement/grasps/grasp_set.h"
#include "shelf_rearrangement/motion/manipulation_planner.h"
#include "shelf_rearrangement/task/monotone_solver.h"
#include "shelf_rearrangement/util/interpolation.h"
#include "shelf_rearrangement/validation/solution_validator.h"
#include "small_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

// True when the straight joint-space line a -> b is clear of the shelf (CollisionWorld, with
// the planner's margin) at the validator step.
bool straightLineClear(CollisionWorld& world, const JointVector& a, const JointVector& b,
                       const HeldObject* held = nullptr) {
  const Config& c = test::config();
  const int n = interpolationSegments(a, b, c.validator.step);
  const double margin = c.collision.safety_margin;
  for (int i = 0; i <= n; ++i) {
    world.setConfiguration(a + (b - a) * (static_cast<double>(i) / n), held);
    if (!world.robotValid(margin) || (held && !world.heldValid(margin, c.collision.max_held_tilt))) return false;
  }
  return true;
}

TrajectorySegment segment(TrajectorySegment::Kind kind, bool holding, std::vector<JointVector> wps) {
  TrajectorySegment s;
  s.kind = kind;
  s.holding = holding;
  s.waypoints = std::move(wps);
  return s;
}

// Picks the object standing at `cell` and puts it back: transit home -> pre-grasp, approach
// (over the object, down to it), lift, transfer back to the pre-grasp, place (in over the
// cell), lower, retreat (up and out). Segment indices as kLift and the others below.
Motion pickAndPutBack(int object, int cell, const Grasp& g, const JointVector& home) {
  Motion m;
  m.object = object;
  m.from = Arrangement::kAtStart;
  m.to = static_cast<int16_t>(cell);
  using K = TrajectorySegment::Kind;
  m.segments.push_back(segment(K::Transit, false, {home, g.q_pregrasp}));
  m.segments.push_back(segment(K::Approach, false, {g.q_pregrasp, g.q_lifted, g.q_grasp}));
  m.segments.push_back(segment(K::Lift, true, {g.q_grasp, g.q_lifted}));
  m.segments.push_back(segment(K::Transfer, true, {g.q_lifted, g.q_pregrasp}));
  m.segments.push_back(segment(K::Place, true, {g.q_pregrasp, g.q_lifted}));
  m.segments.push_back(segment(K::Lower, true, {g.q_lifted, g.q_grasp}));
  m.segments.push_back(segment(K::Retreat, false, {g.q_grasp, g.q_lifted, g.q_pregrasp}));
  return m;
}
constexpr int kLift = 2, kTransfer = 3, kPlace = 4, kLower = 5, kRetreat = 6;

// Where a rejection is expected; kAnywhere for a place the test leaves open.
constexpr int kAnywhere = -2;

// The report's verdict as one assertion: a rejection at (motion, segment, waypoint), -1 for
// none (after every motion), whose message contains `words`.
::testing::AssertionResult rejected(const ValidationReport& r, int motion, int segment, int waypoint,
                                    const std::string& words) {
  auto failure = [&] {
    return ::testing::AssertionFailure() << "'" << r.message << "' at motion " << r.motion << " segment " << r.segment
                                         << " waypoint " << r.waypoint << ": ";
  };
  if (r.valid) return failure() << "the plan passed";
  for (const auto& [want, got, what] :
       {std::tuple{motion, r.motion, "motion"}, std::tuple{segment, r.segment, "segment"},
        std::tuple{waypoint, r.waypoint, "waypoint"}})
    if (want != kAnywhere && want != got) return failure() << "expected " << what << " " << want;
  if (r.message.find(words) == std::string::npos) return failure() << "expected '" << words << "'";
  return ::testing::AssertionSuccess();
}

// A cell and grasp whose straight transit from home is clear of the shelf, found once.
struct HandMade {
  int cell = -1;
  Grasp grasp;
};

class Validator : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Config& c = test::config();
    const Scene& s = c.scene;
    world_ = new CollisionWorld(s, test::robot(), c.ik);
    GraspGenerator gen(*world_, c.grasp, c.collision);
    const JointVector home = test::robot()->home();
    for (int col : {10, 8, 12, 6, 14, 4, 16}) {
      for (int row : {0, 1, 2}) {
        const int cell = s.grid.index(row, col);
        for (const Grasp& g : gen.generate(s.grid.center(cell), 5).grasps)
          if (straightLineClear(*world_, home, g.q_pregrasp)) {
            plan_ = HandMade{cell, g};
            return;
          }
      }
    }
  }
  static void TearDownTestSuite() {
    delete world_;
    world_ = nullptr;
  }
  void SetUp() override { ASSERT_TRUE(plan_.has_value()) << "no cell with a straight transit from home"; }

  static Instance oneObject() {
    Instance inst;
    inst.source = "hand-made";
    const Scene& s = test::scene();
    inst.objects.push_back(test::objectSpec(s, 0, s.grid.center(plan_->cell), plan_->cell));
    return inst;
  }
  static Solution validPlan() {
    Solution sol;
    sol.motions.push_back(pickAndPutBack(0, plan_->cell, plan_->grasp, test::robot()->home()));
    return sol;
  }
  static ValidationReport validate(const Instance& inst, const Solution& sol) {
    const Config& c = test::config();
    return validateSolution(c.scene, c.grasp, c.validator, test::robot(), inst, sol);
  }
  // The hand-made grasp's tool pose `up` above the grasp height and `aside` in the plane, by IK
  // from the grasp configuration.
  static JointVector toolAt(double up, const Eigen::Vector2d& aside = Eigen::Vector2d::Zero()) {
    const Config& c = test::config();
    GraspGenerator gen(*world_, c.grasp, c.collision);
    const Eigen::Isometry3d target =
        gen.toolTarget(c.scene.grid.center(plan_->cell) + aside, plan_->grasp.yaw, 0.0, up);
    std::mt19937_64 rng(11);
    JointVector out;
    if (!world_->kinematics().solve(target, plan_->grasp.q_grasp, rng, out)) {
      ADD_FAILURE() << "no IK solution " << up << " m above the grasp";
      return plan_->grasp.q_grasp;
    }
    return out;
  }

  static CollisionWorld* world_;
  static std::optional<HandMade> plan_;
};
CollisionWorld* Validator::world_ = nullptr;
std::optional<HandMade> Validator::plan_;

}  // namespace

TEST_F(Validator, HandMadePickAndPlacePasses) {
  const ValidationReport r = validate(oneObject(), validPlan());
  EXPECT_TRUE(r.valid) << r.message << " at motion " << r.motion << " segment " << r.segment << " waypoint "
                       << r.waypoint;
  EXPECT_NE(r.message.find("valid"), std::string::npos);
  // Upright throughout (the IK's orientation tolerance), carried at the lift height (the IK's
  // position tolerance and the sag of the straight joint motion to the pre-grasp).
  EXPECT_LT(r.max_held_tilt, 0.01);
  EXPECT_NEAR(r.min_held_clearance, test::config().grasp.lift_height, 0.002);
  // The same plan twice (picked and put back again) is valid too.
  Solution twice = validPlan();
  Motion again = twice.motions[0];
  again.from = static_cast<int16_t>(plan_->cell);
  again.segments[0].waypoints = {plan_->grasp.q_pregrasp, test::robot()->home(), plan_->grasp.q_pregrasp};
  twice.motions.push_back(again);
  const ValidationReport r2 = validate(oneObject(), twice);
  EXPECT_TRUE(r2.valid) << r2.message;
}

TEST_F(Validator, EmptySolutionOfANonTrivialInstanceIsInvalid) {
  const ValidationReport r = validate(oneObject(), Solution());
  EXPECT_FALSE(r.valid);
  // Only an instance without objects is solved by the empty plan (a start position, even on
  // the goal cell, is not the goal arrangement).
  Instance none;
  EXPECT_TRUE(validate(none, Solution()).valid);
}

TEST_F(Validator, WaypointMovedIntoAnObjectIsRejectedAndLocated) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  const JointVector home = test::robot()->home();
  GraspGenerator gen(*world_, c.grasp, c.collision);
  // A second object that stands 3 cm nearer the robot than a cell B far from the plan's cell:
  // at B's grasp configuration X, the palm is inside it. X is inserted into the transit
  // (home -> X -> pre-grasp), which is otherwise clear.
  const int plan_col = s.grid.colOf(plan_->cell);
  bool tested = false;
  for (int col : {plan_col - 5, plan_col + 5, plan_col - 7, plan_col + 7, plan_col - 4, plan_col + 4}) {
    if (col < 0 || col >= s.grid.cols() || tested) continue;
    for (int row : {1, 2, 3}) {
      if (tested) break;
      const int cell_b = s.grid.index(row, col);
      for (const Grasp& gb : gen.generate(s.grid.center(cell_b), 9).grasps) {
        const JointVector& x = gb.q_grasp;
        if (!straightLineClear(*world_, home, x) || !straightLineClear(*world_, x, plan_->grasp.q_pregrasp)) continue;
        const Eigen::Vector2d approach(std::cos(gb.yaw), std::sin(gb.yaw));
        const Eigen::Vector2d obstacle = s.grid.center(cell_b) - 0.03 * approach;
        // Independent confirmation by CollisionWorld: X is in that object.
        world_->setConfiguration(x);
        ASSERT_FALSE(world_->clearOfObjects(&obstacle, 1, 0.0));

        Solution bad = validPlan();
        bad.motions[0].segments[0].waypoints = {home, x, plan_->grasp.q_pregrasp};
        // Control: without the second object the detour is valid.
        const ValidationReport control = validate(oneObject(), bad);
        if (!control.valid) continue;

        Instance two = oneObject();
        two.objects.push_back(test::objectSpec(s, 1, obstacle, s.grid.index(6, col)));
        // The unmodified plan meets no collision with the second object (it fails only at the
        // end: object 1 never reaches its goal).
        const ValidationReport plain = validate(two, validPlan());
        ASSERT_FALSE(plain.valid);
        if (plain.motion != -1) continue;  // the plain transit already passes that object
        EXPECT_NE(plain.message.find("final arrangement"), std::string::npos) << plain.message;

        const ValidationReport r = validate(two, bad);
        EXPECT_TRUE(rejected(r, 0, 0, kAnywhere, "object 1"));
        EXPECT_TRUE(r.waypoint == 0 || r.waypoint == 1) << r.waypoint << ": " << r.message;
        // Exactly at X (the piece's end when the piece before it is clear), or on the way in.
        RecordProperty("rejection", r.message);
        tested = true;
        break;
      }
    }
  }
  EXPECT_TRUE(tested) << "found no clear detour configuration to move into an object";
}

TEST_F(Validator, ObjectInTheGripperPathIsRejected) {
  // A second object standing just in front of the plan's cell (touching-distance plus 5 mm,
  // on the approach line): the palm runs into it on the approach.
  const Config& c = test::config();
  const Scene& s = c.scene;
  const Eigen::Vector2d approach(std::cos(plan_->grasp.yaw), std::sin(plan_->grasp.yaw));
  Instance two = oneObject();
  two.objects.push_back(test::objectSpec(s, 1, s.grid.center(plan_->cell) - 0.065 * approach, s.grid.index(6, 0)));
  const ValidationReport r = validate(two, validPlan());
  EXPECT_TRUE(rejected(r, 0, kAnywhere, kAnywhere, "object 1"));
  EXPECT_GE(r.segment, 0);
  EXPECT_LE(r.segment, 1);  // the transit or the approach
}

TEST_F(Validator, JointLimitViolationIsRejected) {
  Solution bad = validPlan();
  JointVector over = test::robot()->home();
  over[0] = test::robot()->upper()[0] + 0.05;
  bad.motions[0].segments[0].waypoints = {test::robot()->home(), over, plan_->grasp.q_pregrasp};
  EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, 0, 1, "torso_joint_b1"));
}

TEST_F(Validator, DiscontinuityIsRejected) {
  {  // Between segments.
    Solution bad = validPlan();
    bad.motions[0].segments[1].waypoints.front()[3] += 0.01;
    EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, 1, 0, "does not start"));
  }
  {  // The first motion not starting at home.
    Solution bad = validPlan();
    bad.motions[0].segments[0].waypoints.front()[1] += 0.01;
    EXPECT_TRUE(rejected(validate(oneObject(), bad), kAnywhere, 0, kAnywhere, "home"));
  }
  {  // Between motions.
    Solution bad = validPlan();
    Motion again = bad.motions[0];
    again.from = static_cast<int16_t>(plan_->cell);
    bad.motions.push_back(again);  // starts at home, but motion 0 ended at the pre-grasp
    EXPECT_TRUE(rejected(validate(oneObject(), bad), 1, 0, kAnywhere, "motion 0 ended"));
  }
}

TEST_F(Validator, WrongFinalArrangementIsRejected) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  Instance inst = oneObject();
  // The goal is another cell; the plan puts the object back where it stood.
  const int other = s.grid.index(6, s.grid.colOf(plan_->cell));
  inst.objects[0] = test::objectSpec(s, 0, s.grid.center(plan_->cell), other);
  EXPECT_TRUE(rejected(validate(inst, validPlan()), -1, kAnywhere, kAnywhere, "final arrangement"));
}

TEST_F(Validator, InconsistentMotionsAreRejected) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  {  // Claims to place at another cell while the tool lowers the object at the plan's cell.
    Solution bad = validPlan();
    bad.motions[0].to = static_cast<int16_t>(s.grid.index(6, 0));
    EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, kLower, 0, "off the vertical over its target cell"));
  }
  {  // Lifts and lowers without holding the object.
    Solution bad = validPlan();
    for (auto& seg : bad.motions[0].segments) seg.holding = false;
    EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, kLift, 0, "a lift or lowering without the object"));
  }
  {  // Never holds the object (the same motions, none of them a lift or lowering).
    Solution bad = validPlan();
    for (auto& seg : bad.motions[0].segments) {
      seg.holding = false;
      seg.kind = TrajectorySegment::Kind::Transit;
    }
    EXPECT_TRUE(rejected(validate(oneObject(), bad), kAnywhere, kAnywhere, kAnywhere, "never grasped"));
  }
  {  // Wrong `from`.
    Solution bad = validPlan();
    bad.motions[0].from = static_cast<int16_t>(plan_->cell);
    EXPECT_FALSE(validate(oneObject(), bad).valid);
  }
  {  // An object index that does not exist.
    Solution bad = validPlan();
    bad.motions[0].object = 3;
    EXPECT_FALSE(validate(oneObject(), bad).valid);
  }
}

TEST_F(Validator, HeldObjectIsCheckedAgainstTheShelf) {
  // Carrying the object down into the support: the transfer holds it while the tool goes
  // 5 cm lower than the grasp (the held cylinder enters the shelf's support box).
  const Config& c = test::config();
  const Scene& s = c.scene;
  GraspGenerator gen(*world_, c.grasp, c.collision);
  Eigen::Isometry3d low = gen.toolTarget(s.grid.center(plan_->cell), plan_->grasp.yaw, 0.0);
  low.translation().z() -= 0.05;
  std::mt19937_64 rng(3);
  JointVector q_low;
  ASSERT_TRUE(world_->kinematics().solve(low, plan_->grasp.q_grasp, rng, q_low));
  // Without the object the arm alone stays clear there.
  world_->setConfiguration(q_low);
  ASSERT_TRUE(world_->robotValid(0.0));
  Solution bad = validPlan();
  bad.motions[0].segments[kTransfer].waypoints = {plan_->grasp.q_lifted, q_low, plan_->grasp.q_pregrasp};
  const ValidationReport r = validate(oneObject(), bad);
  EXPECT_TRUE(rejected(r, 0, kTransfer, kAnywhere, "held object"));
  EXPECT_NE(r.message.find("support"), std::string::npos) << r.message;
}

// The whole held cylinder is checked against the shelf: a transfer that dips it 1 mm into the
// surface, at the grasp's own position, is rejected where it goes in.
TEST_F(Validator, HeldObjectDippingIntoTheSurfaceIsRejected) {
  const JointVector dip = toolAt(-0.001);
  Solution bad = validPlan();
  bad.motions[0].segments[kTransfer].waypoints = {plan_->grasp.q_lifted, dip, plan_->grasp.q_lifted,
                                                  plan_->grasp.q_pregrasp};
  EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, kTransfer, kAnywhere, "held object penetrates shelf support"));
}

// Carrying the object off without the lift: the transfer starts at the grasp, the object on the
// surface (the lift segment left out).
TEST_F(Validator, CarryingWithoutTheLiftIsRejected) {
  Solution bad = validPlan();
  std::vector<TrajectorySegment>& segs = bad.motions[0].segments;
  segs.erase(segs.begin() + kLift);
  segs[kLift].waypoints.front() = plan_->grasp.q_grasp;  // the transfer, now in the lift's place
  EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, kLift, 0, "without lifting it first"));
}

// A lift of 3 mm instead of lift_height, the transfer going on from there.
TEST_F(Validator, ShallowLiftIsRejected) {
  const JointVector low = toolAt(0.003);
  Solution bad = validPlan();
  std::vector<TrajectorySegment>& segs = bad.motions[0].segments;
  segs[kLift].waypoints.back() = low;
  segs[kTransfer].waypoints.insert(segs[kTransfer].waypoints.begin(), low);
  EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, kLift, 1, "lifts the object only 3.0 mm"));
}

// Letting go of the object lift_height above its cell: the lowering left out, the retreat
// starting where the place ended.
TEST_F(Validator, ReleasingWithoutTheLoweringIsRejected) {
  Solution bad = validPlan();
  std::vector<TrajectorySegment>& segs = bad.motions[0].segments;
  segs.erase(segs.begin() + kLower);
  segs[kLower].waypoints.erase(segs[kLower].waypoints.begin());  // the retreat, from q_lifted
  EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, kLower, 0, "without lowering it"));
}

// A lift that swings the tool 2 cm sideways on its way up.
TEST_F(Validator, LiftOffTheVerticalIsRejected) {
  const Eigen::Vector2d aside(-std::sin(plan_->grasp.yaw), std::cos(plan_->grasp.yaw));
  const JointVector swung = toolAt(0.005, 0.02 * aside);
  Solution bad = validPlan();
  std::vector<TrajectorySegment>& segs = bad.motions[0].segments;
  segs[kLift].waypoints.insert(segs[kLift].waypoints.begin() + 1, swung);
  EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, kLift, 0, "off the vertical over where it stood"));
}

// The transfer rolls the wrist at the pre-grasp, 5 degrees past the tilt bound, and back. With
// the bound 10 degrees higher the same plan is valid, so the tilt alone rejects it.
TEST_F(Validator, HeldObjectTiltedPastTheBoundIsRejected) {
  const Config& c = test::config();
  const double roll = c.validator.max_held_tilt + 5.0 * kDegToRad;
  JointVector rolled = plan_->grasp.q_pregrasp;
  const int last = static_cast<int>(rolled.size()) - 1;
  rolled[last] += rolled[last] + roll <= test::robot()->upper()[last] ? roll : -roll;
  Solution bad = validPlan();
  bad.motions[0].segments[kTransfer].waypoints = {plan_->grasp.q_lifted, plan_->grasp.q_pregrasp, rolled,
                                                  plan_->grasp.q_pregrasp};
  EXPECT_TRUE(rejected(validate(oneObject(), bad), 0, kTransfer, 1, "tilted"));
  ValidatorSettings loose = c.validator;
  loose.max_held_tilt = roll + 5.0 * kDegToRad;
  const ValidationReport r = validateSolution(c.scene, c.grasp, loose, test::robot(), oneObject(), bad);
  EXPECT_TRUE(r.valid) << r.message;
}

namespace {

// A real plan: CIRS on the small roadmap, shortcut as the pipeline does, not yet validated.
struct RealPlan {
  Instance instance;
  Solution solution;
};

// Where the validator must report the first failure of a broken segment: the first state at the
// validator's step where CollisionWorld (the planner's own check, exact with no margin for link
// boxes against an upright cylinder) finds the arm touching an object standing at `xy`.
struct FirstContact {
  int waypoint = -1;  // as ValidationReport::waypoint; -1: no contact
  std::string where;  // the part of the report's message that locates the state
};

FirstContact firstContact(CollisionWorld& world, const TrajectorySegment& seg, const Eigen::Vector2d& xy) {
  const double step = test::config().validator.step;
  const auto touches = [&](const JointVector& q) {
    world.setConfiguration(q);
    return !world.clearOfObjects(&xy, 1, 0.0);
  };
  if (touches(seg.waypoints.front())) return {0, "waypoint 0:"};
  for (int w = 0; w + 1 < static_cast<int>(seg.waypoints.size()); ++w) {
    const JointVector &a = seg.waypoints[w], &b = seg.waypoints[w + 1];
    const int pieces = interpolationSegments(a, b, step);
    for (int i = 1; i <= pieces; ++i) {
      if (!touches(a + (b - a) * (static_cast<double>(i) / pieces))) continue;
      if (i == pieces) return {w + 1, "waypoint " + std::to_string(w + 1) + ":"};
      return {w, "between waypoints " + std::to_string(w) + " and " + std::to_string(w + 1) + " (step " +
                     std::to_string(i) + " of " + std::to_string(pieces) + ")"};
    }
  }
  return {};
}

class ValidatorMovedObject : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Config& c = test::smallConfig();
    const Scene& s = c.scene;
    world_ = new CollisionWorld(s, test::robot(), c.ik);
    for (const auto& [n, seed] : std::vector<std::pair<int, unsigned>>{{4, 1}, {4, 3}, {5, 2}, {5, 3}, {3, 1}}) {
      const Instance inst = generateInstance(s, n, seed);
      ManipulationPlanner oracle(test::smallRoadmap(), *world_, c.manipulation(), inst, 1);
      CirsSolver cirs(oracle);
      SearchTree tree;
      const Arrangement start = Arrangement::start(inst);
      const SolveResult r =
          cirs.solve(tree, tree.addRoot(start, oracle.home()), Arrangement::goal(inst), Deadline::in(30));
      if (!r.solved) continue;
      Solution sol = tree.traceBack(r.goal_node);
      oracle.smooth(sol, start, Deadline::never());
      plans_.push_back({inst, sol});
      if (plans_.size() == 2) break;
    }
  }
  static void TearDownTestSuite() {
    delete world_;
    world_ = nullptr;
    plans_.clear();
  }
  void SetUp() override { ASSERT_FALSE(plans_.empty()) << "CIRS solved none of the candidate instances"; }

  static ValidationReport validate(const RealPlan& p, const Solution& sol) {
    const Config& c = test::smallConfig();
    return validateSolution(c.scene, c.grasp, c.validator, test::robot(), p.instance, sol);
  }
  static Arrangement before(const RealPlan& p, int m) {
    Arrangement a = Arrangement::start(p.instance);
    for (int i = 0; i < m; ++i) a.where[p.solution.motions[i].object] = p.solution.motions[i].to;
    return a;
  }
  // Whether `seg` keeps to the joint limits and is clear of the shelf, the arm itself and every
  // other object of motion m (the validator's own check, the moved object left out): then the
  // moved object is the only thing it can hit.
  static bool clearButForTheMovedObject(const RealPlan& p, int m, const TrajectorySegment& seg) {
    const Config& c = test::smallConfig();
    const Scene& s = c.scene;
    const auto robot = test::robot();
    const Arrangement a = before(p, m);
    IndependentCollisionCheck check(s, c.grasp, robot, p.instance.size());
    for (int k = 0; k < p.instance.size(); ++k)
      check.setObject(k, positionOf(s, p.instance, a, k), k != p.solution.motions[m].object);
    check.setHolding(seg.holding);
    for (const JointVector& q : seg.waypoints)
      if ((q.array() < robot->lower().array()).any() || (q.array() > robot->upper().array()).any()) return false;
    for (std::size_t w = 0; w + 1 < seg.waypoints.size(); ++w) {
      const JointVector &a0 = seg.waypoints[w], &b0 = seg.waypoints[w + 1];
      const int pieces = interpolationSegments(a0, b0, c.validator.step);
      for (int i = 0; i <= pieces; ++i)
        if (!check.collision(a0 + (b0 - a0) * (static_cast<double>(i) / pieces)).empty()) return false;
    }
    return true;
  }
  // The configuration with the tool `depth` further along the straight grasp motion `straight`
  // (pre-grasp -> grasp) than its grasp: the palm inside the object there.
  static std::optional<JointVector> deeper(const TrajectorySegment& straight, double depth) {
    Kinematics& kin = world_->kinematics();
    const JointVector& q = straight.waypoints.back();
    const Eigen::Isometry3d at = kin.toolPose(q);
    Eigen::Isometry3d target = at;
    target.translation() +=
        depth * (at.translation() - kin.toolPose(straight.waypoints.front()).translation()).normalized();
    std::mt19937_64 rng(7);
    JointVector out;
    if (!kin.solve(target, q, rng, out)) return std::nullopt;
    return out;
  }

  // Over the motions of the plans: `breakMotion` returns the index of the segment it replaced
  // (or -1 to skip the motion) and where the moved object stands during it. The first broken
  // plan in which only the moved object is in the way must be reported invalid at the first
  // state where the arm enters it, naming it.
  using Breaker = std::function<int(const RealPlan&, int m, TrajectorySegment& seg, Eigen::Vector2d& object_xy)>;
  static void expectRejectedWhereTheArmEntersTheMovedObject(const Breaker& breakMotion) {
    int tried = 0;
    for (const RealPlan& p : plans_)
      for (int m = 0; m < static_cast<int>(p.solution.motions.size()); ++m) {
        TrajectorySegment seg;
        Eigen::Vector2d xy;
        const int s = breakMotion(p, m, seg, xy);
        if (s < 0) continue;
        ++tried;
        const FirstContact contact = firstContact(*world_, seg, xy);
        if (contact.waypoint < 0 || !clearButForTheMovedObject(p, m, seg)) continue;
        Solution broken = p.solution;
        broken.motions[m].segments[s] = seg;
        const int k = p.solution.motions[m].object;
        const ValidationReport r = validate(p, broken);
        std::cout << "[moved object] " << p.instance.source << " motion " << m << ": " << r.message << "\n";
        EXPECT_TRUE(rejected(r, m, s, contact.waypoint, contact.where));
        EXPECT_NE(r.message.find("penetrates object " + std::to_string(k) + " "), std::string::npos) << r.message;
        return;
      }
    ADD_FAILURE() << "no motion of " << plans_.size() << " plans could be broken so (" << tried << " tried)";
  }

  static CollisionWorld* world_;
  static std::vector<RealPlan> plans_;
};
CollisionWorld* ValidatorMovedObject::world_ = nullptr;
std::vector<RealPlan> ValidatorMovedObject::plans_;

using Kind = TrajectorySegment::Kind;

}  // namespace

// The real plans themselves are valid with the moved object checked in every segment where it
// is not held, the grasp and release configurations included.
TEST_F(ValidatorMovedObject, RealPlansAreValid) {
  for (const RealPlan& p : plans_) {
    const ValidationReport r = validate(p, p.solution);
    EXPECT_TRUE(r.valid) << p.instance.source << ": " << r.message;
  }
}

// Motions replayed on several threads at once give, field by field, the report of one thread
// replaying them in order: for the valid plans, and for a plan broken in two motions (a waypoint
// past a joint limit in the second and in the last), whose first failure is the one reported.
TEST_F(ValidatorMovedObject, MotionsReplayedAtOnceGiveTheReportOfAReplayInOrder) {
  const Config& c = test::smallConfig();
  const auto validateOn = [&](const RealPlan& p, const Solution& sol, int threads) {
    ValidatorSettings settings = c.validator;
    settings.threads = threads;
    return validateSolution(c.scene, c.grasp, settings, test::robot(), p.instance, sol);
  };
  const auto expectSame = [](const ValidationReport& a, const ValidationReport& b) {
    EXPECT_EQ(a.valid, b.valid);
    EXPECT_EQ(a.message, b.message);
    EXPECT_EQ(a.motion, b.motion);
    EXPECT_EQ(a.segment, b.segment);
    EXPECT_EQ(a.waypoint, b.waypoint);
    EXPECT_EQ(a.max_held_tilt, b.max_held_tilt);
    EXPECT_EQ(a.min_held_clearance, b.min_held_clearance);
  };
  int broken_plans = 0;
  for (const RealPlan& p : plans_) {
    const ValidationReport in_order = validateOn(p, p.solution, 1);
    EXPECT_TRUE(in_order.valid) << in_order.message;
    for (int threads : {2, 4}) expectSame(validateOn(p, p.solution, threads), in_order);
    const int motions = static_cast<int>(p.solution.motions.size());
    if (motions < 3) continue;
    Solution broken = p.solution;
    for (int m : {1, motions - 1}) {
      JointVector& q = broken.motions[m].segments[2].waypoints[0];
      q[0] = test::robot()->upper()[0] + 0.1;
    }
    const ValidationReport first = validateOn(p, broken, 1);
    EXPECT_FALSE(first.valid);
    EXPECT_EQ(first.motion, 1) << first.message;
    EXPECT_EQ(first.segment, 2) << first.message;
    for (int threads : {2, 4}) expectSame(validateOn(p, broken, threads), first);
    ++broken_plans;
  }
  EXPECT_GE(broken_plans, 1);
}

// The approach turns the wrist (the last joint by pi/2) on its way in and back at the grasp: the
// fingers, now above and below the grasp point, sweep through the object to be picked.
TEST_F(ValidatorMovedObject, ApproachWithTheWristTurnedIsRejected) {
  expectRejectedWhereTheArmEntersTheMovedObject(
      [](const RealPlan& p, int m, TrajectorySegment& seg, Eigen::Vector2d& xy) {
        const Motion& mo = p.solution.motions[m];
        EXPECT_EQ(mo.segments[1].kind, Kind::Approach);
        seg = mo.segments[1];
        JointVector turned = seg.waypoints.back();
        const int last = static_cast<int>(turned.size()) - 1;
        turned[last] += turned[last] + M_PI / 2 <= test::robot()->upper()[last] ? M_PI / 2 : -M_PI / 2;
        seg.waypoints.insert(seg.waypoints.end() - 1, turned);
        xy = positionOf(test::smallConfig().scene, p.instance, before(p, m), mo.object);
        return 1;
      });
}

// After placing, the retreat first pushes the tool 3 cm further in than the grasp (the palm
// through the object just placed), then backs out as planned.
TEST_F(ValidatorMovedObject, RetreatThroughThePlacedObjectIsRejected) {
  expectRejectedWhereTheArmEntersTheMovedObject(
      [](const RealPlan& p, int m, TrajectorySegment& seg, Eigen::Vector2d& xy) {
        const Motion& mo = p.solution.motions[m];
        EXPECT_EQ(mo.segments[kPlace].kind, Kind::Place);
        EXPECT_EQ(mo.segments[kRetreat].kind, Kind::Retreat);
        const std::optional<JointVector> in = deeper(mo.segments[kPlace], 0.03);
        if (!in) return -1;
        seg = mo.segments[kRetreat];
        seg.waypoints.insert(seg.waypoints.begin() + 1, {*in, seg.waypoints.front()});
        xy = test::smallConfig().scene.grid.center(mo.to);
        return kRetreat;
      });
}

// The transit reaches the pre-grasp, dips 3 cm beyond the grasp (the palm through the object to
// be picked) and comes back to the pre-grasp, where the approach starts as planned.
TEST_F(ValidatorMovedObject, TransitThroughTheObjectToPickIsRejected) {
  expectRejectedWhereTheArmEntersTheMovedObject(
      [](const RealPlan& p, int m, TrajectorySegment& seg, Eigen::Vector2d& xy) {
        const Motion& mo = p.solution.motions[m];
        EXPECT_EQ(mo.segments[0].kind, Kind::Transit);
        const std::optional<JointVector> in = deeper(mo.segments[1], 0.03);
        if (!in) return -1;
        seg = mo.segments[0];
        seg.waypoints.insert(seg.waypoints.end(), {*in, seg.waypoints.back()});
        xy = positionOf(test::smallConfig().scene, p.instance, before(p, m), mo.object);
        return 0;
      });
}

namespace {

// 1000 configurations (half uniform in the limits, half with the tool in the shelf above the
// objects), the 12 goal objects, CollisionWorld's and the validator's verdicts on each.
struct Agreement {
  int n = 0, cw_contact = 0, cw_clear = 0;
  std::vector<std::string> contact_missed;   // CollisionWorld: contact at margin 0; validator: none
  std::vector<std::string> margin_violated;  // CollisionWorld: safety margin clear; validator: penetration
  int clear_1mm_but_penetrating = 0;
  int clear_0_but_penetrating = 0;  // CollisionWorld clear at margin 0; validator: penetration
};

const Agreement& agreement() {
  static const Agreement a = [] {
    Agreement r;
    const Config& c = test::config();
    const Scene& s = c.scene;
    const auto robot = test::robot();
    CollisionWorld world(s, robot, c.ik);
    GraspGenerator gen(world, c.grasp, c.collision);
    IndependentCollisionCheck check(s, c.grasp, robot, 12);
    std::vector<Eigen::Vector2d> objects;
    for (int k = 0; k < 12; ++k) {
      objects.push_back(s.grid.center(s.goal_cells[k]));
      check.setObject(k, objects.back());
    }
    r.n = std::getenv("SHELF_AGREEMENT_SAMPLES") ? std::atoi(std::getenv("SHELF_AGREEMENT_SAMPLES")) : 1000;
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<JointVector> configs;
    while (static_cast<int>(configs.size()) < r.n / 2) configs.push_back(uniformConfiguration(*robot, rng));
    for (int tries = 0; static_cast<int>(configs.size()) < r.n && tries < 20 * r.n; ++tries) {
      const Eigen::Vector3d p =
          c.roadmap.biased_region_min.array() +
          (c.roadmap.biased_region_max - c.roadmap.biased_region_min).array() * Eigen::Array3d(u(rng), u(rng), u(rng));
      Eigen::Isometry3d t =
          gen.toolTarget(p.head<2>(), c.grasp.approach_yaws[rng() % c.grasp.approach_yaws.size()], 0.0);
      t.translation() = p;
      JointVector q;
      if (world.kinematics().solve(t, uniformConfiguration(*robot, rng), rng, q, 5)) configs.push_back(q);
    }
    r.n = static_cast<int>(configs.size());
    for (const JointVector& q : configs) {
      world.setConfiguration(q);
      const std::string hit = check.collision(q);
      std::ostringstream where;
      where.precision(17);
      where << " at q = [" << q.transpose() << "]";
      if (!world.valid(objects.data(), 12, 0.0, c.collision.max_held_tilt)) {
        ++r.cw_contact;
        if (hit.empty()) r.contact_missed.push_back("validator finds no penetration" + where.str());
      }
      if (world.valid(objects.data(), 12, c.collision.safety_margin, c.collision.max_held_tilt)) {
        ++r.cw_clear;
        if (!hit.empty()) r.margin_violated.push_back(hit + where.str());
      }
      if (world.valid(objects.data(), 12, 0.001, c.collision.max_held_tilt) && !hit.empty())
        ++r.clear_1mm_but_penetrating;
      if (world.valid(objects.data(), 12, 0.0, c.collision.max_held_tilt) && !hit.empty()) ++r.clear_0_but_penetrating;
    }
    return r;
  }();
  return a;
}

}  // namespace

// The validator (margin-free, link boxes against objects decided exactly in its own code) finds
// every contact CollisionWorld finds with no margin. CollisionWorld at margin 0 is exact for
// link boxes against objects, so every contact it finds here (no held object) is real.
TEST(IndependentCollisionCheck, FindsEveryContactCollisionWorldFinds) {
  const Agreement& a = agreement();
  ASSERT_GE(a.n, 1000);
  EXPECT_GT(a.cw_contact, a.n / 5);
  EXPECT_TRUE(a.contact_missed.empty()) << a.contact_missed.size() << " missed, first: " << a.contact_missed.front();
}

// A configuration CollisionWorld finds clear with the planner's safety margin (2 mm) is free of
// penetration by the validator, so planner and validator never disagree on these samples
// (both decide link boxes against objects exactly; against shelf and self the margin covers
// the difference between CollisionWorld's checks and the validator's GJK/EPA).
TEST(IndependentCollisionCheck, SafetyMarginClearMeansNoPenetration) {
  const Agreement& a = agreement();
  EXPECT_GT(a.cw_clear, a.n / 10);
  EXPECT_TRUE(a.margin_violated.empty()) << a.margin_violated.size()
                                         << " violations, first: " << a.margin_violated.front();
  RecordProperty("collisionworld_1mm_clear_but_penetrating", a.clear_1mm_but_penetrating);
  RecordProperty("collisionworld_0mm_clear_but_penetrating", a.clear_0_but_penetrating);
}

// The configuration where Bullet's GJK/EPA missed a real penetration (arm_right_link_5_r into
// object 2 at (0.89, -0.125), the 12 goal objects standing): the exact box-cylinder test finds
// it, and without the objects nothing penetrates.
TEST(IndependentCollisionCheck, FindsLinkBoxInObjectBulletMissed) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  const auto robot = test::robot();
  JointVector q(robot->dof());
  ASSERT_EQ(q.size(), 8);
  q << 0.58574432083411432, 2.9714787599395982, -1.2396207525320184, 0.97392905587458589, -0.20070625552928986,
      0.50363972155352721, 0.72413254520028625, 0.50309381576480439;
  IndependentCollisionCheck check(s, c.grasp, robot, 12);
  for (int k = 0; k < 12; ++k) check.setObject(k, s.grid.center(s.goal_cells[k]));
  ASSERT_LT((s.grid.center(s.goal_cells[2]) - Eigen::Vector2d(0.89, -0.125)).norm(), 1e-3);
  const std::string hit = check.collision(q);
  EXPECT_NE(hit.find("object 2"), std::string::npos) << hit;
  EXPECT_NE(hit.find("link"), std::string::npos) << hit;
  // Only object 2 there: still found; every object absent: clear.
  for (int k = 0; k < 12; ++k) check.setObject(k, s.grid.center(s.goal_cells[k]), k == 2);
  EXPECT_NE(check.collision(q).find("object 2"), std::string::npos);
  check.setObject(2, s.grid.center(s.goal_cells[2]), false);
  EXPECT_EQ(check.collision(q), "");
}

namespace {

// Exact overlap of two oriented boxes by the separating-axis theorem: the smallest overlap of
// their projections over the 15 axes (> 0: they penetrate that deep at least along every axis;
// < 0: separated).
double satOverlap(const Eigen::Isometry3d& a, const Eigen::Vector3d& ha, const Eigen::Isometry3d& b,
                  const Eigen::Vector3d& hb) {
  const Eigen::Matrix3d& A = a.linear();
  const Eigen::Matrix3d& B = b.linear();
  const Eigen::Vector3d d = b.translation() - a.translation();
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(A.col(i));
    axes.push_back(B.col(i));
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = A.col(i).cross(B.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  double overlap = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& u : axes) {
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += ha[i] * std::abs(u.dot(A.col(i)));
      rb += hb[i] * std::abs(u.dot(B.col(i)));
    }
    overlap = std::min(overlap, ra + rb - std::abs(u.dot(d)));
  }
  return overlap;
}

}  // namespace

// Against the shelf and itself every shape is a box, so the separating-axis test is an exact
// oracle: on 2000 configurations (half uniform, half reaching into the shelf) the validator
// finds penetration exactly when some checked pair overlaps (beyond 0.01 mm either way).
TEST(IndependentCollisionCheck, MatchesExactBoxOracleAgainstShelfAndSelf) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  const auto robot = test::robot();
  Kinematics kin(robot, c.ik);
  CollisionWorld world(s, robot, c.ik);
  GraspGenerator gen(world, c.grasp, c.collision);
  IndependentCollisionCheck check(s, c.grasp, robot, 0);
  const auto& links = robot->links();
  for (const LinkInfo& l : links)
    for (const Primitive& p : l.collision) ASSERT_EQ(p.type, Primitive::Type::Box) << l.name;
  // Rigid bodies as the validator numbers them; pairs on one body or one moving joint apart skip.
  std::vector<int> body(links.size(), 0);
  for (std::size_t i = 1; i < links.size(); ++i)
    body[i] = body[i - 1] + (robot->chain().getSegment(i - 1).getJoint().getType() != KDL::Joint::None);
  ASSERT_TRUE(c.robot.disabled_collision_pairs.empty());

  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<JointVector> configs;
  while (configs.size() < 1000) configs.push_back(uniformConfiguration(*robot, rng));
  for (int tries = 0; configs.size() < 2000 && tries < 40000; ++tries) {
    // Tool anywhere in the shelf's interior and around its walls and ceiling.
    const Eigen::Vector3d p(0.80 + 0.56 * u(rng), -0.80 + 1.6 * u(rng), 1.04 + 0.55 * u(rng));
    Eigen::Isometry3d t = gen.toolTarget(p.head<2>(), c.grasp.approach_yaws[rng() % c.grasp.approach_yaws.size()], 0.0);
    t.translation() = p;
    JointVector q;
    if (kin.solve(t, uniformConfiguration(*robot, rng), rng, q, 5)) configs.push_back(q);
  }
  ASSERT_EQ(configs.size(), 2000u);
  int colliding = 0, missed = 0, spurious = 0;
  std::vector<Eigen::Isometry3d> poses;
  for (const JointVector& q : configs) {
    kin.linkPoses(q, poses);
    std::vector<std::tuple<int, Eigen::Isometry3d, Eigen::Vector3d>> boxes;
    for (std::size_t l = 0; l < links.size(); ++l)
      for (const Primitive& p : links[l].collision)
        boxes.emplace_back(static_cast<int>(l), poses[l] * p.origin, p.dims / 2);
    double deepest = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto& [li, ti, hi] = boxes[i];
      for (const Box& b : s.obstacles) {
        Eigen::Isometry3d tb = Eigen::Isometry3d::Identity();
        tb.translation() = b.center;
        deepest = std::max(deepest, satOverlap(ti, hi, tb, b.size / 2));
      }
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const auto& [lj, tj, hj] = boxes[j];
        if (std::abs(body[li] - body[lj]) <= 1) continue;
        deepest = std::max(deepest, satOverlap(ti, hi, tj, hj));
      }
    }
    const std::string hit = check.collision(q);
    if (deepest > 0) ++colliding;
    if (deepest > 1e-5 && hit.empty()) {
      ++missed;
      ADD_FAILURE() << "exact overlap " << deepest * 1000 << " mm missed at q = " << q.transpose();
    }
    if (deepest < -1e-5 && !hit.empty()) {
      ++spurious;
      ADD_FAILURE() << "validator: " << hit << ", but separated by " << -deepest * 1000
                    << " mm at q = " << q.transpose();
    }
  }
  EXPECT_EQ(missed, 0);
  EXPECT_EQ(spurious, 0);
  EXPECT_GT(colliding, 200);
  EXPECT_LT(colliding, 1900);
}
