#include "shelf_rearrangement/robot/kinematics.h"

#include <cmath>

namespace shelf {
namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
    t.translation()(r) = f.p(r);
  }
  return t;
}

KDL::Frame toKdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& m = t.linear();
  return KDL::Frame(KDL::Rotation(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

// Puts each revolute angle into its limits by whole turns where possible (LMA ignores limits).
bool wrapIntoLimits(const RobotModel& robot, JointVector& q) {
  for (int i = 0; i < q.size(); ++i) {
    while (q[i] > robot.upper()[i] && q[i] - 2 * M_PI >= robot.lower()[i]) q[i] -= 2 * M_PI;
    while (q[i] < robot.lower()[i] && q[i] + 2 * M_PI <= robot.upper()[i]) q[i] += 2 * M_PI;
  }
  return robot.withinLimits(q);
}

}  // namespace

Kinematics::Kinematics(std::shared_ptr<const RobotModel> robot, const IkSettings& ik)
    : robot_(std::move(robot)),
      settings_(ik),
      chain_(std::make_unique<const KDL::Chain>(robot_->chain())),
      fk_(*chain_),
      jac_solver_(*chain_),
      ik_(*chain_, 1e-6, ik.max_iterations, 1e-12),
      q_kdl_(robot_->dof()),
      q_out_kdl_(robot_->dof()),
      jac_(robot_->dof()),
      frames_(robot_->chain().getNrOfSegments()) {
  // RobotModel builds each segment with its frame to tip the URDF joint origin and, for a
  // revolute joint, the axis through the origin's point in the parent frame (origin.M * axis).
  int joint = 0;
  for (const KDL::Segment& kdl : chain_->segments) {
    const KDL::Frame& origin = kdl.getFrameToTip();
    Segment s;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) s.rotation(r, c) = origin.M(r, c);
      s.translation(r) = origin.p(r);
    }
    s.rotation_cross.setZero();
    s.rotation_axis_axis.setZero();
    if (kdl.getJoint().getType() != KDL::Joint::None) {
      const KDL::Vector parent_axis = kdl.getJoint().JointAxis();
      const Eigen::Vector3d a =
          s.rotation.transpose() * Eigen::Vector3d(parent_axis.x(), parent_axis.y(), parent_axis.z()).normalized();
      Eigen::Matrix3d cross;
      cross << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
      s.joint = joint++;
      s.rotation_cross = s.rotation * cross;
      s.rotation_axis_axis = s.rotation * a * a.transpose();
    }
    segments_.push_back(s);
  }
}

void Kinematics::linkPoses(const JointVector& q, std::vector<Eigen::Isometry3d>& poses) {
  poses.resize(segments_.size() + 1);
  poses[0] = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    const Eigen::Isometry3d& parent = poses[i];
    Eigen::Isometry3d& pose = poses[i + 1];
    if (s.joint < 0) {
      pose.linear().noalias() = parent.linear() * s.rotation;
    } else {
      const double t = q[s.joint], c = std::cos(t), sn = std::sin(t);
      const Eigen::Matrix3d local = c * s.rotation + sn * s.rotation_cross + (1.0 - c) * s.rotation_axis_axis;
      pose.linear().noalias() = parent.linear() * local;
    }
    pose.translation().noalias() = parent.linear() * s.translation;
    pose.translation() += parent.translation();
    pose.makeAffine();
  }
}

void Kinematics::linkPosesReference(const JointVector& q, std::vector<Eigen::Isometry3d>& poses) {
  q_kdl_.data = q;
  fk_.JntToCart(q_kdl_, frames_);
  poses.resize(frames_.size() + 1);
  poses[0] = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < frames_.size(); ++i) poses[i + 1] = toEigen(frames_[i]);
}

Eigen::Isometry3d Kinematics::toolPose(const JointVector& q) {
  q_kdl_.data = q;
  KDL::Frame f;
  fk_.JntToCart(q_kdl_, f);
  return toEigen(f);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> Kinematics::jacobian(const JointVector& q) {
  q_kdl_.data = q;
  jac_solver_.JntToJac(q_kdl_, jac_);
  return jac_.data;
}

std::pair<double, double> Kinematics::poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double dp = (a.translation() - b.translation()).norm();
  const double dr = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return {dp, dr};
}

bool Kinematics::solveFrom(const KDL::Frame& target, const JointVector& seed, const Eigen::Isometry3d& target_pose,
                           JointVector& out) {
  q_kdl_.data = seed;
  // LMA's return code also flags solutions that meet our tolerances; the pose check decides.
  ik_.CartToJnt(q_kdl_, target, q_out_kdl_);
  JointVector q = q_out_kdl_.data;
  if (!q.allFinite() || !wrapIntoLimits(*robot_, q)) return false;
  const auto [dp, dr] = poseError(toolPose(q), target_pose);
  if (dp > settings_.position_tolerance || dr > settings_.orientation_tolerance) return false;
  out = q;
  return true;
}

bool Kinematics::solve(const Eigen::Isometry3d& target, const JointVector& seed, std::mt19937_64& rng,
                       JointVector& out) {
  return solve(target, seed, rng, out, settings_.restarts);
}

bool Kinematics::solve(const Eigen::Isometry3d& target, const JointVector& seed, std::mt19937_64& rng, JointVector& out,
                       int restarts) {
  const KDL::Frame goal = toKdl(target);
  if (solveFrom(goal, seed, target, out)) return true;
  for (int i = 0; i < restarts; ++i)
    if (solveFrom(goal, uniformConfiguration(*robot_, rng), target, out)) return true;
  return false;
}

JointVector uniformConfiguration(const RobotModel& robot, std::mt19937_64& rng) {
  JointVector q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(robot.lower()[i], robot.upper()[i])(rng);
  return q;
}

}  // namespace shelf
