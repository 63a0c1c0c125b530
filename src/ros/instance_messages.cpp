#include "instance_messages.h"

#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "shelf_rearrangement/util/input_error.h"

namespace shelf_ros {

geometry_msgs::Pose poseMessage(const Eigen::Isometry3d& p) {
  const Eigen::Quaterniond q(p.rotation());
  geometry_msgs::Pose m;
  m.position.x = p.translation().x();
  m.position.y = p.translation().y();
  m.position.z = p.translation().z();
  m.orientation.x = q.x();
  m.orientation.y = q.y();
  m.orientation.z = q.z();
  m.orientation.w = q.w();
  return m;
}
bool shelfOffset(const geometry_msgs::Transform& shelf_in_base, Eigen::Vector3d& offset, std::string& why) {
  const Eigen::Quaterniond q(shelf_in_base.rotation.w, shelf_in_base.rotation.x, shelf_in_base.rotation.y,
                             shelf_in_base.rotation.z);
  const double turned = Eigen::AngleAxisd(q.normalized()).angle() * 180.0 / M_PI;
  if (!(turned <= kMaxShelfTurnDegrees)) {
    std::ostringstream text;
    text << "the shelf frame is turned by " << turned << " degrees against the base link; the planner's shelf "
         << "stands axis-aligned with it (at most " << kMaxShelfTurnDegrees << " degrees)";
    why = text.str();
    return false;
  }
  offset = Eigen::Vector3d(shelf_in_base.translation.x, shelf_in_base.translation.y, shelf_in_base.translation.z);
  return true;
}

namespace {

Eigen::Vector2d inPlanningFrame(const geometry_msgs::Point& p, const geometry_msgs::TransformStamped& to_planning) {
  geometry_msgs::Point out;
  tf2::doTransform(p, out, to_planning);
  return {out.x, out.y};
}

}  // namespace

shelf::Instance toInstance(const shelf_rearrangement::ShelfObjects& msg, const geometry_msgs::Transform& to_planning,
                           const shelf::Scene& scene, const std::string& source) {
  geometry_msgs::TransformStamped transform;
  transform.transform = to_planning;
  shelf::Instance instance;
  instance.source = source;
  if (msg.objects.empty()) throw shelf::InputError(source, "objects", "no objects");
  for (std::size_t i = 0; i < msg.objects.size(); ++i) {
    const shelf_rearrangement::ShelfObject& o = msg.objects[i];
    shelf::ObjectSpec spec;
    spec.id = o.id;
    spec.start = inPlanningFrame(o.position, transform);
    if (o.has_goal_cell) {
      if (o.goal_cell < 0 || o.goal_cell >= scene.grid.size())
        throw shelf::InputError(source, "objects[" + std::to_string(i) + "].goal_cell",
                                "no such cell (0.." + std::to_string(scene.grid.size() - 1) + ")");
      spec.goal_cell = o.goal_cell;
      spec.goal = scene.grid.center(o.goal_cell);
    } else {
      spec.goal = inPlanningFrame(o.goal_position, transform);
      // The nearest cell; validateInstance rejects a goal that is not on its centre.
      spec.goal_cell = scene.grid.cellAt(spec.goal, std::numeric_limits<double>::infinity());
    }
    instance.objects.push_back(spec);
  }
  shelf::validateInstance(instance, scene);
  return instance;
}

void fillObjectFrames(const shelf::Scene& scene, const shelf::Instance& instance,
                      const shelf::ObjectPlacement& placement, const std::string& parent, const ros::Time& stamp,
                      std::vector<geometry_msgs::TransformStamped>& frames) {
  frames.resize(instance.objects.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    geometry_msgs::TransformStamped& f = frames[k];
    f.header.stamp = stamp;
    f.header.frame_id = parent;
    f.child_frame_id = "object_" + std::to_string(instance.objects[k].id);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (static_cast<int>(k) == placement.held) {
      pose = placement.held_pose;
    } else {
      const Eigen::Vector2d xy = k < placement.positions.size() ? placement.positions[k] : instance.objects[k].start;
      pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), scene.objectCenterZ());
    }
    const geometry_msgs::Pose m = poseMessage(pose);
    f.transform.translation.x = m.position.x;
    f.transform.translation.y = m.position.y;
    f.transform.translation.z = m.position.z;
    f.transform.rotation = m.orientation;
  }
}

}  // namespace shelf_ros
