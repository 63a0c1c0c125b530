#include "shelf_rearrangement/robot/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "shelf_rearrangement/util/input_error.h"

namespace shelf {
namespace {

KDL::Frame toKdl(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return KDL::Frame(KDL::Rotation::Quaternion(x, y, z, w), KDL::Vector(p.position.x, p.position.y, p.position.z));
}

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

std::vector<Primitive> collisionOf(const urdf::Link& link, const std::string& file) {
  std::vector<Primitive> out;
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    Primitive p;
    p.origin = toEigen(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        p.type = Primitive::Type::Box;
        p.dims = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        p.type = Primitive::Type::Cylinder;
        p.dims = Eigen::Vector3d(cy.radius, cy.length, 0.0);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*c->geometry);
        p.type = Primitive::Type::Sphere;
        p.dims = Eigen::Vector3d(s.radius, 0.0, 0.0);
        break;
      }
      default: throw InputError(file, "link " + link.name, "collision geometry must be a box, cylinder or sphere");
    }
    if (!(p.dims.array() >= 0.0).all() || p.dims.maxCoeff() <= 0.0)
      throw InputError(file, "link " + link.name, "collision geometry has a non-positive size");
    out.push_back(p);
  }
  return out;
}

// Values the settings give per planning joint (the home pose, the accelerations) as a joint vector.
JointVector perJoint(const RobotSettings& settings, const std::vector<double>& values, int dof, const char* key) {
  if (values.size() != static_cast<std::size_t>(dof))
    throw InputError(settings.source_file, key, "expected " + std::to_string(dof) + " numbers");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), dof);
}

}  // namespace

std::shared_ptr<const RobotModel> RobotModel::load(const RobotSettings& settings) {
  const std::string& file = settings.urdf_path;
  std::ifstream in(file);
  if (!in) throw InputError(settings.source_file, "robot.urdf", "cannot open URDF file " + file);
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model) throw InputError(file, "", "not a valid URDF (urdfdom could not parse it)");

  auto robot = std::make_shared<RobotModel>();
  robot->urdf_path_ = file;
  if (!model->getLink(settings.base_link))
    throw InputError(settings.source_file, "robot.base_link", "no link '" + settings.base_link + "' in " + file);
  urdf::LinkConstSharedPtr tip = model->getLink(settings.tool_link);
  if (!tip)
    throw InputError(settings.source_file, "robot.tool_link", "no link '" + settings.tool_link + "' in " + file);

  // Walk from the tool up to the base, then build the chain base -> tool.
  std::vector<urdf::LinkConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr l = tip; l; l = l->getParent()) {
    path.push_back(l);
    if (l->name == settings.base_link) break;
  }
  if (path.back()->name != settings.base_link)
    throw InputError(settings.source_file, "robot.tool_link", "tool link is not below the base link in " + file);
  std::reverse(path.begin(), path.end());

  std::vector<double> lo, hi, vel;
  robot->links_.push_back({path[0]->name, -1, false, collisionOf(*path[0], file)});
  for (std::size_t i = 1; i < path.size(); ++i) {
    const urdf::Link& link = *path[i];
    const urdf::Joint& j = *link.parent_joint;
    const KDL::Frame origin = toKdl(j.parent_to_joint_origin_transform);
    KDL::Joint kj(j.name, KDL::Joint::None);
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      const KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
      kj = KDL::Joint(j.name, origin.p, origin.M * axis, KDL::Joint::RotAxis);
      const bool limited = j.type == urdf::Joint::REVOLUTE && j.limits;
      robot->joint_names_.push_back(j.name);
      lo.push_back(limited ? j.limits->lower : -M_PI);
      hi.push_back(limited ? j.limits->upper : M_PI);
      vel.push_back(j.limits && j.limits->velocity > 0 ? j.limits->velocity : 1.0);
    } else if (j.type != urdf::Joint::FIXED) {
      throw InputError(file, "joint " + j.name, "only revolute, continuous and fixed joints are supported");
    }
    robot->chain_.addSegment(KDL::Segment(link.name, kj, origin));
    robot->links_.push_back({link.name, static_cast<int>(i) - 1, false, collisionOf(link, file)});
  }
  // The tool and everything fixed to it up to the last moving joint holds the object.
  for (int i = static_cast<int>(robot->links_.size()) - 1; i > 0; --i) {
    robot->links_[i].rigid_with_tool = true;
    if (robot->chain_.getSegment(i - 1).getJoint().getType() != KDL::Joint::None) break;
  }

  if (robot->joint_names_ != settings.planning_joints) {
    std::string found;
    for (const auto& n : robot->joint_names_) found += n + " ";
    throw InputError(settings.source_file, "robot.planning_joints",
                     "do not match the moving joints from base to tool in the URDF: " + found);
  }
  const int n = robot->dof();
  if (n > kMaxDof) throw InputError(file, "", "more than " + std::to_string(kMaxDof) + " moving joints");
  robot->lower_ = Eigen::Map<const Eigen::VectorXd>(lo.data(), n);
  robot->upper_ = Eigen::Map<const Eigen::VectorXd>(hi.data(), n);
  robot->max_velocity_ = Eigen::Map<const Eigen::VectorXd>(vel.data(), n);
  robot->home_ = perJoint(settings, settings.home, n, "robot.home");
  if (!robot->withinLimits(robot->home_))
    throw InputError(settings.source_file, "robot.home", "outside the URDF's joint limits");
  robot->max_acceleration_ = perJoint(settings, settings.max_joint_acceleration, n, "motion.max_joint_acceleration");
  for (const auto& pair : settings.disabled_collision_pairs)
    for (const std::string& name : {pair.first, pair.second})
      if (robot->linkIndex(name) < 0)
        throw InputError(settings.source_file, "robot.disabled_collision_pairs", "no link '" + name + "' on the chain");
  robot->disabled_collision_pairs_ = settings.disabled_collision_pairs;
  return robot;
}

bool RobotModel::withinLimits(const JointVector& q, double tolerance) const {
  return q.size() == dof() && (q.array() >= lower_.array() - tolerance).all() &&
         (q.array() <= upper_.array() + tolerance).all();
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace shelf
