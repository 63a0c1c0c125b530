#include "shelf_rearrangement/motion/playback.h"

#include <algorithm>

namespace shelf {
namespace {

bool strictlyIncreasing(const std::vector<TrajectorySample>& samples) {
  for (std::size_t i = 1; i < samples.size(); ++i)
    if (!(samples[i].t > samples[i - 1].t)) return false;
  return true;
}

// When each move picks its object up and puts it down, from the samples' holding flags (a
// sample's flag covers the piece up to the next sample). False when a move has no holding
// piece or names no object of the instance.
bool findCarries(const Solution& solution, const std::vector<TrajectorySample>& samples, const Instance& instance,
                 std::vector<Playback::Carry>& out) {
  const int moves = static_cast<int>(solution.motions.size());
  out.assign(moves, Playback::Carry());
  std::vector<bool> seen(moves, false);
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const int m = samples[i].motion;
    if (!samples[i].holding || m < 0 || m >= moves) continue;
    if (!seen[m]) out[m].t_pick = samples[i].t;
    out[m].t_place = samples[i + 1].t;
    seen[m] = true;
  }
  for (int m = 0; m < moves; ++m) {
    out[m].object = solution.motions[m].object;
    out[m].to_cell = solution.motions[m].to;
    if (!seen[m] || out[m].object < 0 || out[m].object >= instance.size()) return false;
  }
  return true;
}

Eigen::Vector3d standing(const Scene& scene, const Eigen::Vector2d& xy) {
  return {xy.x(), xy.y(), scene.objectCenterZ()};
}

}  // namespace

Eigen::Isometry3d heldObjectPose(const Scene& scene, const GraspSettings& grasp, const Eigen::Isometry3d& tool_pose) {
  const Eigen::Vector3d up = (tool_pose.rotation() * grasp.tool_up_axis.normalized()).normalized();
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up).toRotationMatrix();
  p.translation() = tool_pose.translation() - up * (0.5 * scene.object_height - grasp.below_top);
  return p;
}

void configurationAt(const std::vector<TrajectorySample>& samples, double t, JointVector& q) {
  if (t <= samples.front().t) {
    q = samples.front().q;
    return;
  }
  if (t >= samples.back().t) {
    q = samples.back().q;
    return;
  }
  const auto after =
      std::upper_bound(samples.begin(), samples.end(), t, [](double v, const TrajectorySample& s) { return v < s.t; });
  const TrajectorySample& b = *after;
  const TrajectorySample& a = *(after - 1);
  const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  q = a.q + u * (b.q - a.q);
}

bool Playback::build(const Solution& solution, std::vector<TrajectorySample> samples, const Instance& instance,
                     Playback& out, std::string& why) {
  if (samples.size() < 2 || !strictlyIncreasing(samples) || !findCarries(solution, samples, instance, out.carries_)) {
    why = "the plan's timed trajectory is empty, not strictly increasing, or has a move without a carry";
    return false;
  }
  out.samples_ = std::move(samples);
  out.start_positions_.clear();
  for (const ObjectSpec& o : instance.objects) out.start_positions_.push_back(o.start);
  return true;
}

void Playback::stateAt(double t, const Scene& scene, const GraspSettings& grasp, Kinematics& kinematics,
                       PlaybackState& out) const {
  configurationAt(samples_, t, out.q);
  out.objects.positions = start_positions_;  // same size each time: no allocation
  out.objects.held = -1;
  // Carries happen one after another: every carry before t is done, the first not done is held
  // now or still to come.
  for (const Carry& c : carries_) {
    if (t >= c.t_place) {
      out.objects.positions[c.object] = scene.grid.center(c.to_cell);
      continue;
    }
    if (t >= c.t_pick) {
      out.objects.held = c.object;
      out.objects.held_pose = heldObjectPose(scene, grasp, kinematics.toolPose(out.q));
    }
    break;
  }
}

std::vector<Playback::CarryOffset> Playback::carryOffsets(const Scene& scene, const GraspSettings& grasp,
                                                          Kinematics& kinematics) const {
  std::vector<CarryOffset> offsets;
  std::vector<Eigen::Vector2d> at = start_positions_;
  JointVector q;
  for (const Carry& c : carries_) {
    configurationAt(samples_, c.t_pick, q);
    const Eigen::Vector3d pick = heldObjectPose(scene, grasp, kinematics.toolPose(q)).translation();
    configurationAt(samples_, c.t_place, q);
    const Eigen::Vector3d place = heldObjectPose(scene, grasp, kinematics.toolPose(q)).translation();
    const Eigen::Vector2d cell = scene.grid.center(c.to_cell);
    offsets.push_back(
        {c.object, (pick - standing(scene, at[c.object])).norm(), (place - standing(scene, cell)).norm()});
    at[c.object] = cell;
  }
  return offsets;
}

}  // namespace shelf
