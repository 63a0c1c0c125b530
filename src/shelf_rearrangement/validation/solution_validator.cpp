#include "shelf_rearrangement/validation/solution_validator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/util/interpolation.h"
#include "shelf_rearrangement/util/parallel.h"
#include "shelf_rearrangement/validation/replay_world.h"

namespace shelf {
namespace {

constexpr double kContinuityTolerance = 1e-6;     // rad, max-norm between consecutive pieces
constexpr double kGraspPositionTolerance = 2e-3;  // m, tool point vs the object's grasp point
constexpr double kGraspTiltTolerance = 0.02;      // rad, tool up axis vs world +z at grasp/release

std::string where(int16_t w) { return w == Arrangement::kAtStart ? "its start" : "cell " + std::to_string(w); }

using Kind = TrajectorySegment::Kind;
bool isLiftOrLower(const TrajectorySegment& seg) { return seg.kind == Kind::Lift || seg.kind == Kind::Lower; }

// What the replay of one motion found: the report's fields for it (the first failure, the held
// object's figures) and what it counted.
struct MotionVerdict {
  ValidationReport report;
  long checks = 0, waypoints = 0;
};

// The replay of single motions, each from the arrangement and the configuration the motions
// before it leave: each check returns false after writing the first failure to the verdict. One
// per thread (its collision world is its own).
class MotionReplay {
 public:
  MotionReplay(const Scene& scene, const GraspSettings& grasp, const ValidatorSettings& validator,
               std::shared_ptr<const RobotModel> robot, const Instance& instance, const Deadline& stop)
      : scene_(scene),
        grasp_(grasp),
        validator_(validator),
        robot_(std::move(robot)),
        instance_(instance),
        stop_(stop),
        world_(scene, grasp, robot_, instance.size()),
        held_(standardHeldObject(scene, grasp)),
        cur_(Arrangement::start(instance)) {}

  // Motion m, which starts from the arrangement `before` at configuration `from`.
  MotionVerdict replay(int m, const Motion& mo, const Arrangement& before, const JointVector& from) {
    MotionVerdict verdict;
    verdict_ = &verdict;
    cur_ = before;
    prev_ = from;
    motion(m, mo);
    verdict_ = nullptr;
    return verdict;
  }

 private:
  bool fail(int m, int s, int w, const std::string& msg) {
    ValidationReport& r = verdict_->report;
    r.valid = false;
    r.motion = m;
    r.segment = s;
    r.waypoint = w;
    r.message = msg;
    return false;
  }
  // How far the tool's up axis (the held object's axis) is from the vertical, radians.
  double tiltOf(const Eigen::Isometry3d& tool) const;
  // Whether the tool, at q, grasps an object standing at xy (the grasp rule).
  bool graspsAt(const JointVector& q, const Eigen::Vector2d& xy, std::string& why);
  bool motion(int m, const Motion& mo);
  // What the motion says before its trajectory: the object, where it stands, a free target cell.
  bool motionHeader(int m, const Motion& mo, const std::string& mname);
  bool segment(int m, int s, const Motion& mo, bool& grasped, bool& released);
  bool waypointsInLimits(int m, int s, const TrajectorySegment& seg, const std::string& sname);
  bool continuous(int m, int s, const TrajectorySegment& seg, const std::string& sname);
  // The replay itself: the first waypoint, then every piece at the validator step.
  bool collisionFree(int m, int s, const TrajectorySegment& seg, const std::string& sname);
  // What is wrong at state q of seg, or empty: a collision, a held object tilted past the bound,
  // a lift or lowering off the vertical through its grasp point. `at_contact`: the grasp (first
  // state of a lift) or the release (last state of a lowering), where the held object stands on
  // the shelf's support.
  std::string stateFault(const JointVector& q, const TrajectorySegment& seg, bool at_contact);
  // How high the tool is above the grasp height at q, metres.
  double aboveGrasp(const JointVector& q) {
    return world_.kinematics().toolPose(q).translation().z() - graspZ(scene_, grasp_);
  }
  // A lift must end lift_height up, a lowering start there.
  bool liftedFully(int m, int s, const TrajectorySegment& seg, const std::string& sname);

  const Scene& scene_;
  const GraspSettings& grasp_;
  const ValidatorSettings& validator_;
  std::shared_ptr<const RobotModel> robot_;
  const Instance& instance_;
  const Deadline& stop_;
  ReplayWorld world_;
  HeldObject held_;
  MotionVerdict* verdict_ = nullptr;  // of the motion in progress
  Arrangement cur_;
  JointVector prev_;
  Eigen::Vector2d from_xy_, to_xy_;  // of the motion in progress
};

double MotionReplay::tiltOf(const Eigen::Isometry3d& tool) const {
  const double up = (tool.linear() * grasp_.tool_up_axis.normalized()).z();
  return std::acos(std::min(1.0, std::max(-1.0, up)));
}

bool MotionReplay::graspsAt(const JointVector& q, const Eigen::Vector2d& xy, std::string& why) {
  const Eigen::Isometry3d t = world_.kinematics().toolPose(q);
  const double dp = (t.translation() - Eigen::Vector3d(xy.x(), xy.y(), graspZ(scene_, grasp_))).norm();
  const double tilt = tiltOf(t);
  why =
      "tool point " + formatFixed(dp * 1000.0, 1) + " mm from the grasp point, tilted " + formatFixed(tilt, 3) + " rad";
  return dp <= kGraspPositionTolerance && tilt <= kGraspTiltTolerance;
}

bool MotionReplay::motionHeader(int m, const Motion& mo, const std::string& mname) {
  const int n = instance_.size();
  if (mo.object < 0 || mo.object >= n) return fail(m, -1, -1, mname + ": no object " + std::to_string(mo.object));
  const int k = mo.object;
  if (mo.from != cur_.where[k])
    return fail(m, -1, -1,
                mname + ": says object " + std::to_string(k) + " moves from " + where(mo.from) + ", but it stands at " +
                    where(cur_.where[k]));
  if (mo.to < 0 || mo.to >= scene_.grid.size()) return fail(m, -1, -1, mname + ": target is not a grid cell");
  if (mo.segments.empty()) return fail(m, -1, -1, mname + ": no trajectory");
  from_xy_ = positionOf(scene_, instance_, cur_, k);
  to_xy_ = scene_.grid.center(mo.to);
  for (int j = 0; j < n; ++j)
    if (j != k && (positionOf(scene_, instance_, cur_, j) - to_xy_).norm() < 2.0 * scene_.object_radius - 1e-9)
      return fail(m, -1, -1,
                  mname + ": target cell " + std::to_string(mo.to) + " is occupied by object " + std::to_string(j));
  return true;
}

bool MotionReplay::motion(int m, const Motion& mo) {
  const std::string mname = "motion " + std::to_string(m);
  if (!motionHeader(m, mo, mname)) return false;
  const int k = mo.object;
  world_.placeObjects(instance_, cur_);
  bool grasped = false, released = false;
  for (int s = 0; s < static_cast<int>(mo.segments.size()); ++s) {
    if (stop_.expired()) return fail(m, s, -1, "stopped before the end");
    if (!segment(m, s, mo, grasped, released)) return false;
  }
  if (!grasped)
    return fail(m, -1, -1, mname + ": no holding segment, object " + std::to_string(k) + " is never grasped");
  if (!released) {
    std::string why;
    if (mo.segments.back().kind != Kind::Lower)
      return fail(m, static_cast<int>(mo.segments.size()) - 1, -1,
                  mname + ": ends holding the object without lowering it onto cell " + std::to_string(mo.to));
    if (!graspsAt(prev_, to_xy_, why))
      return fail(m, static_cast<int>(mo.segments.size()) - 1, -1,
                  mname + ": ends holding the object away from cell " + std::to_string(mo.to) + " (" + why + ")");
  }
  return true;
}

bool MotionReplay::segment(int m, int s, const Motion& mo, bool& grasped, bool& released) {
  const TrajectorySegment& seg = mo.segments[s];
  const std::string sname = "motion " + std::to_string(m) + " (object " + std::to_string(mo.object) + ") segment " +
                            std::to_string(s) + " (" + kindName(seg.kind) + (seg.holding ? ", holding" : "") + ")";
  if (seg.waypoints.empty()) return fail(m, s, -1, sname + ": no waypoints");
  if (!waypointsInLimits(m, s, seg, sname) || !continuous(m, s, seg, sname)) return false;
  // Grasp where the object stands; release at the target cell.
  std::string why;
  if (isLiftOrLower(seg) && !seg.holding) return fail(m, s, 0, sname + ": a lift or lowering without the object");
  if (seg.holding) {
    if (released) return fail(m, s, 0, sname + ": object grasped again after its release");
    if (!grasped && seg.kind != Kind::Lift)
      return fail(m, s, 0,
                  sname + ": carries the object without lifting it first (the first holding segment must be a lift)");
    if (!grasped && !graspsAt(seg.waypoints.front(), from_xy_, why))
      return fail(m, s, 0, sname + ": holds the object but does not grasp it where it stands (" + why + ")");
    grasped = true;
  } else if (grasped && !released) {
    if (mo.segments[s - 1].kind != Kind::Lower)
      return fail(m, s, 0,
                  sname + ": releases the object without lowering it (the last holding segment must be a lowering)");
    if (!graspsAt(seg.waypoints.front(), to_xy_, why))
      return fail(m, s, 0, sname + ": releases the object away from cell " + std::to_string(mo.to) + " (" + why + ")");
    released = true;
  }
  // The moved object is in the hand while held; otherwise it stands where it stood up to the
  // grasp and where it was put from the release on, checked like any other object. No link
  // pair is exempt, not even at the grasp and release configurations: the open gripper
  // clears the object there (the knuckles end 5 mm short of it, the pads 13 mm to each side).
  // The one pair exempt is the held object and the shelf's support, at the grasp and release
  // states only (stateFault).
  world_.setHolding(seg.holding);
  world_.setObject(mo.object, released ? to_xy_ : from_xy_, !seg.holding);
  if (!collisionFree(m, s, seg, sname) || !liftedFully(m, s, seg, sname)) return false;
  verdict_->waypoints += static_cast<long>(seg.waypoints.size());
  prev_ = seg.waypoints.back();
  return true;
}

bool MotionReplay::waypointsInLimits(int m, int s, const TrajectorySegment& seg, const std::string& sname) {
  const RobotModel& robot = *robot_;
  const int dof = robot.dof();
  for (int w = 0; w < static_cast<int>(seg.waypoints.size()); ++w) {
    const JointVector& q = seg.waypoints[w];
    if (q.size() != dof) return fail(m, s, w, sname + " waypoint " + std::to_string(w) + ": wrong joint count");
    if (!q.allFinite()) return fail(m, s, w, sname + " waypoint " + std::to_string(w) + ": not finite");
    for (int j = 0; j < dof; ++j)
      if (q[j] < robot.lower()[j] - 1e-9 || q[j] > robot.upper()[j] + 1e-9)
        return fail(m, s, w,
                    sname + " waypoint " + std::to_string(w) + ": joint " + robot.jointNames()[j] + " = " +
                        formatFixed(q[j]) + " outside [" + formatFixed(robot.lower()[j]) + ", " +
                        formatFixed(robot.upper()[j]) + "]");
  }
  return true;
}

bool MotionReplay::continuous(int m, int s, const TrajectorySegment& seg, const std::string& sname) {
  const double jump = (seg.waypoints.front() - prev_).cwiseAbs().maxCoeff();
  if (jump <= kContinuityTolerance) return true;
  const std::string after = (m == 0 && s == 0) ? "the robot's home"
                            : s == 0           ? "where motion " + std::to_string(m - 1) + " ended"
                                               : "where segment " + std::to_string(s - 1) + " ended";
  return fail(m, s, 0, sname + ": does not start at " + after + " (jump of " + formatFixed(jump) + " rad)");
}

std::string MotionReplay::stateFault(const JointVector& q, const TrajectorySegment& seg, bool at_contact) {
  if (seg.holding) {
    const Eigen::Isometry3d tool = world_.kinematics().toolPose(q);
    const double tilt = tiltOf(tool);
    ValidationReport& report = verdict_->report;
    report.max_held_tilt = std::max(report.max_held_tilt, tilt);
    if (!isLiftOrLower(seg)) {
      // The cylinder's lowest point: from its centre half the height down the axis, then the
      // radius across it, towards where the end face slopes down.
      const Eigen::Isometry3d object = tool * held_.tool_T_object;
      const Eigen::Vector3d axis = object.linear().col(2) * (object.linear()(2, 2) >= 0 ? 1.0 : -1.0);
      Eigen::Vector3d across = Eigen::Vector3d::UnitZ() - axis.z() * axis;
      across = across.norm() > 1e-12 ? across.normalized() : Eigen::Vector3d::Zero();
      const Eigen::Vector3d lowest =
          object.translation() - scene_.object_height / 2 * axis - scene_.object_radius * across;
      if (scene_.overSupport(lowest.head<2>()))
        report.min_held_clearance = std::min(report.min_held_clearance, lowest.z() - scene_.surface_z);
    }
    if (tilt > validator_.max_held_tilt + 1e-9)
      return "the held object is tilted " + formatFixed(tilt / kDegToRad, 2) + " deg from upright (bound " +
             formatFixed(validator_.max_held_tilt / kDegToRad, 2) + " deg)";
    if (isLiftOrLower(seg)) {
      const Eigen::Vector2d& xy = seg.kind == Kind::Lift ? from_xy_ : to_xy_;
      const double off = (tool.translation().head<2>() - xy).norm();
      const double z = tool.translation().z() - graspZ(scene_, grasp_);
      if (off > kGraspPositionTolerance || z < -kGraspPositionTolerance ||
          z > grasp_.lift_height + kGraspPositionTolerance)
        return std::string(seg.kind == Kind::Lift ? "lifts the object off the vertical over where it stood"
                                                  : "lowers the object off the vertical over its target cell") +
               " (the tool " + formatFixed(off * 1000.0, 1) + " mm aside, " + formatFixed(z * 1000.0, 1) +
               " mm above the grasp height; lift_height " + formatFixed(grasp_.lift_height * 1000.0, 1) + " mm)";
    }
  }
  world_.setHeldOnSupport(at_contact);
  ++verdict_->checks;
  return world_.collision(q);
}

bool MotionReplay::liftedFully(int m, int s, const TrajectorySegment& seg, const std::string& sname) {
  if (!isLiftOrLower(seg)) return true;
  const bool lift = seg.kind == Kind::Lift;
  const int w = lift ? static_cast<int>(seg.waypoints.size()) - 1 : 0;
  const double z = aboveGrasp(seg.waypoints[w]);
  if (z >= grasp_.lift_height - kGraspPositionTolerance) return true;
  return fail(m, s, w,
              sname + (lift ? ": lifts the object only " : ": lowers the object from only ") +
                  formatFixed(z * 1000.0, 1) + " mm (lift_height " + formatFixed(grasp_.lift_height * 1000.0, 1) +
                  " mm)");
}

bool MotionReplay::collisionFree(int m, int s, const TrajectorySegment& seg, const std::string& sname) {
  const int last = static_cast<int>(seg.waypoints.size()) - 1;
  const bool front_at_contact = seg.kind == Kind::Lift || (seg.kind == Kind::Lower && last == 0);
  std::string hit = stateFault(seg.waypoints.front(), seg, front_at_contact);
  if (!hit.empty()) return fail(m, s, 0, sname + " waypoint 0: " + hit);
  for (int w = 0; w < last; ++w) {
    const JointVector& a = seg.waypoints[w];
    const JointVector& b = seg.waypoints[w + 1];
    const int pieces = interpolationSegments(a, b, validator_.step);
    for (int i = 1; i <= pieces; ++i) {
      const JointVector q = a + (b - a) * (static_cast<double>(i) / pieces);
      hit = stateFault(q, seg, seg.kind == Kind::Lower && w + 1 == last && i == pieces);
      if (hit.empty()) continue;
      if (i == pieces) return fail(m, s, w + 1, sname + " waypoint " + std::to_string(w + 1) + ": " + hit);
      return fail(m, s, w,
                  sname + " between waypoints " + std::to_string(w) + " and " + std::to_string(w + 1) + " (step " +
                      std::to_string(i) + " of " + std::to_string(pieces) + "): " + hit);
    }
  }
  return true;
}

// The motions replayed at once, each from where the motions before it leave the objects and the
// robot, then their verdicts joined in order: the report is the one a replay in order would
// give, the first failure and the figures up to it.
void replayAll(const Scene& scene, const GraspSettings& grasp, const ValidatorSettings& validator,
               std::shared_ptr<const RobotModel> robot, const Instance& instance, const Solution& solution,
               const Deadline& stop, ValidationReport& rep) {
  const int motions = static_cast<int>(solution.motions.size());
  // Where each motion starts when those before it are valid (a failing one is reported before
  // any motion after it is looked at); before[motions]: where the plan leaves the objects.
  std::vector<Arrangement> before(motions + 1, Arrangement::start(instance));
  std::vector<JointVector> from(motions + 1, robot->home());
  for (int m = 1; m <= motions; ++m) {
    const Motion& last = solution.motions[m - 1];
    before[m] = before[m - 1];
    from[m] = from[m - 1];
    if (last.object >= 0 && last.object < instance.size()) before[m].where[last.object] = last.to;
    if (!last.segments.empty() && !last.segments.back().waypoints.empty())
      from[m] = last.segments.back().waypoints.back();
  }
  const int threads =
      std::max(1, std::min(motions, validator.threads > 0 ? validator.threads
                                                          : static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<std::unique_ptr<MotionReplay>> replays;
  for (int t = 0; t < threads; ++t)
    replays.push_back(std::make_unique<MotionReplay>(scene, grasp, validator, robot, instance, stop));
  std::vector<MotionVerdict> verdicts(motions);
  std::atomic<int> first_failure{motions};
  parallelFor(motions, threads, [&](int t, int m) {
    if (m > first_failure.load()) return;
    verdicts[m] = replays[t]->replay(m, solution.motions[m], before[m], from[m]);
    if (verdicts[m].report.valid) return;
    for (int seen = first_failure.load(); m < seen && !first_failure.compare_exchange_weak(seen, m);) {
    }
  });
  long checks = 0, waypoints = 0;
  for (int m = 0; m < motions; ++m) {
    const ValidationReport& v = verdicts[m].report;
    rep.max_held_tilt = std::max(rep.max_held_tilt, v.max_held_tilt);
    rep.min_held_clearance = std::min(rep.min_held_clearance, v.min_held_clearance);
    checks += verdicts[m].checks;
    waypoints += verdicts[m].waypoints;
    if (v.valid) continue;
    rep.valid = false;
    rep.motion = v.motion;
    rep.segment = v.segment;
    rep.waypoint = v.waypoint;
    rep.message = v.message;
    return;
  }
  const Arrangement goal = Arrangement::goal(instance);
  const Arrangement& end = before[motions];
  if (end != goal) {
    std::string diff;
    for (int k = 0; k < instance.size(); ++k)
      if (end.where[k] != goal.where[k])
        diff += " object " + std::to_string(k) + " at " + where(end.where[k]) + " (goal cell " +
                std::to_string(goal.where[k]) + ");";
    rep.valid = false;
    rep.message = "final arrangement is not the goal:" + diff;
    return;
  }
  rep.message = "valid: " + std::to_string(motions) + " motions, " + std::to_string(waypoints) + " waypoints, " +
                std::to_string(checks) + " configurations checked";
}

}  // namespace

IndependentCollisionCheck::IndependentCollisionCheck(const Scene& scene, const GraspSettings& grasp,
                                                     std::shared_ptr<const RobotModel> robot, int objects)
    : world_(std::make_unique<ReplayWorld>(scene, grasp, std::move(robot), objects)) {}
IndependentCollisionCheck::~IndependentCollisionCheck() = default;
void IndependentCollisionCheck::setObject(int k, const Eigen::Vector2d& xy, bool present) {
  world_->setObject(k, xy, present);
}
void IndependentCollisionCheck::setHolding(bool holding) { world_->setHolding(holding); }
void IndependentCollisionCheck::setHeldOnSupport(bool on_support) { world_->setHeldOnSupport(on_support); }
std::string IndependentCollisionCheck::collision(const JointVector& q) { return world_->collision(q); }

ValidationReport validateSolution(const Scene& scene, const GraspSettings& grasp, const ValidatorSettings& validator,
                                  std::shared_ptr<const RobotModel> robot, const Instance& instance,
                                  const Solution& solution, const Deadline& stop) {
  ValidationReport rep;
  auto fail = [&rep](const std::string& msg) {
    rep.valid = false;
    rep.message = msg;
    return rep;
  };
  const int n = instance.size();
  if (n > kMaxObjects) return fail("more than " + std::to_string(kMaxObjects) + " objects");
  for (int k = 0; k < n; ++k)
    if (instance.objects[k].goal_cell < 0 || instance.objects[k].goal_cell >= scene.grid.size())
      return fail("object " + std::to_string(k) + " has no goal cell");
  if (solution.motions.empty()) {
    if (Arrangement::start(instance) != Arrangement::goal(instance))
      return fail("empty solution, but the objects do not start at their goals");
    rep.message = "valid: nothing to move";
    return rep;
  }
  replayAll(scene, grasp, validator, std::move(robot), instance, solution, stop, rep);
  return rep;
}

}  // namespace shelf
