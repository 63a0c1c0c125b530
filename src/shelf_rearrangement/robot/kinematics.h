#pragma once
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <memory>
#include <random>
#include <vector>

#include "shelf_rearrangement/robot/robot_model.h"

namespace shelf {

// Forward kinematics, Jacobian and inverse kinematics on a RobotModel. IK and the Jacobian are
// orocos-kdl's solvers; the link poses every collision check needs are a chain product of our
// own (below), and KDL's recursive solver stays as the reference the validator and the tests
// use. Holds solver buffers, so one per thread; nothing here allocates after construction.
class Kinematics {
 public:
  Kinematics(std::shared_ptr<const RobotModel> robot, const IkSettings& ik);

  const RobotModel& robot() const { return *robot_; }
  const IkSettings& settings() const { return settings_; }
  // Pose of every link of the chain (index as RobotModel::links()) in the base frame.
  void linkPoses(const JointVector& q, std::vector<Eigen::Isometry3d>& poses);
  // The same poses from KDL's recursive solver: independent of linkPoses' product, and about
  // twice as slow (an axis-angle rotation and a frame product per segment, then a copy).
  void linkPosesReference(const JointVector& q, std::vector<Eigen::Isometry3d>& poses);
  Eigen::Isometry3d toolPose(const JointVector& q);
  // 6 x dof geometric Jacobian of the tool point (linear rows first), in the base frame.
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const JointVector& q);

  // Solves for a configuration within the joint limits whose tool pose matches `target` within
  // the IK tolerances. Tries `seed` first, then up to `restarts` uniform random seeds drawn
  // from `rng`. Returns false when none converges.
  bool solve(const Eigen::Isometry3d& target, const JointVector& seed, std::mt19937_64& rng, JointVector& out);
  bool solve(const Eigen::Isometry3d& target, const JointVector& seed, std::mt19937_64& rng, JointVector& out,
             int restarts);
  // Pose error between two tool poses: translation norm and rotation angle.
  static std::pair<double, double> poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

 private:
  bool solveFrom(const KDL::Frame& target, const JointVector& seed, const Eigen::Isometry3d& target_pose,
                 JointVector& out);

  // One segment of the chain product: its link's pose is the parent's times the joint origin
  // times the joint's rotation. By Rodrigues, origin.M * Rot(axis, t) = cos t * M + sin t * M[a]x
  // + (1 - cos t) * M a a^T, so the three matrices are kept and the product costs one sincos.
  struct Segment {
    int joint = -1;  // index into q, -1 for a fixed joint
    Eigen::Matrix3d rotation, rotation_cross, rotation_axis_axis;
    Eigen::Vector3d translation;
  };

  std::shared_ptr<const RobotModel> robot_;
  IkSettings settings_;
  std::vector<Segment> segments_;
  // A private copy of the robot's chain for the solvers: KDL::Joint::pose caches its last
  // rotation in mutable members, so solvers on one shared chain race between threads (and the
  // parallel roadmap build came out different from run to run). Held by pointer so that the
  // solvers' references survive a move.
  std::unique_ptr<const KDL::Chain> chain_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jac_solver_;
  KDL::ChainIkSolverPos_LMA ik_;
  KDL::JntArray q_kdl_, q_out_kdl_;
  KDL::Jacobian jac_;
  std::vector<KDL::Frame> frames_;
};

JointVector uniformConfiguration(const RobotModel& robot, std::mt19937_64& rng);

}  // namespace shelf
