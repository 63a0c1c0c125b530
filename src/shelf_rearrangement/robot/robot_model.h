#pragma once
#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <memory>
#include <string>
#include <vector>

#include "shelf_rearrangement/robot/robot_settings.h"

namespace shelf {

// Joint vectors live on the stack (fixed capacity, no heap): they are made in every hot loop.
constexpr int kMaxDof = 12;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;

// A collision primitive of a link, in the link frame.
struct Primitive {
  enum class Type { Box, Cylinder, Sphere };
  Type type = Type::Box;
  Eigen::Vector3d dims = Eigen::Vector3d::Zero();  // box: size; cylinder: radius, length, 0; sphere: radius
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

struct LinkInfo {
  std::string name;
  int parent = -1;               // index of the parent link in the chain, -1 for the base
  bool rigid_with_tool = false;  // moves rigidly with the tool link (holds the grasped object)
  std::vector<Primitive> collision;
};

// The planning chain from base_link to the tool link, read from a URDF with urdfdom and turned
// into an orocos-kdl chain. Immutable after loading; share it between threads. Link index i > 0
// is the child of KDL segment i-1, link 0 is the base.
class RobotModel {
 public:
  // Throws InputError naming the URDF file (or the config key) on a missing or broken model.
  static std::shared_ptr<const RobotModel> load(const RobotSettings& settings);

  int dof() const { return static_cast<int>(joint_names_.size()); }
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  const JointVector& lower() const { return lower_; }
  const JointVector& upper() const { return upper_; }
  const JointVector& maxVelocity() const { return max_velocity_; }
  const JointVector& maxAcceleration() const { return max_acceleration_; }  // from the settings
  const JointVector& home() const { return home_; }
  bool withinLimits(const JointVector& q, double tolerance = 1e-9) const;
  const KDL::Chain& chain() const { return chain_; }
  const std::vector<LinkInfo>& links() const { return links_; }
  int linkIndex(const std::string& name) const;  // -1 when not on the chain
  int toolLink() const { return static_cast<int>(links_.size()) - 1; }
  // Link pairs never checked against each other (beyond those one moving joint apart).
  const std::vector<std::pair<std::string, std::string>>& disabledCollisionPairs() const {
    return disabled_collision_pairs_;
  }
  const std::string& urdfPath() const { return urdf_path_; }

 private:
  std::string urdf_path_;
  KDL::Chain chain_;
  std::vector<std::string> joint_names_;
  JointVector lower_, upper_, max_velocity_, max_acceleration_, home_;
  std::vector<LinkInfo> links_;
  std::vector<std::pair<std::string, std::string>> disabled_collision_pairs_;
};

}  // namespace shelf
