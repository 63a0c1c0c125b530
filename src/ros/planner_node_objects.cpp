// Instances from messages (ShelfObjects in any frame TF knows) on ~set_instance and the ~objects
// topic, and the object_<id> frames planner_node broadcasts.
#include <tf2/exceptions.h>

#include <exception>
#include <utility>

#include "instance_messages.h"
#include "planner_node.h"

namespace shelf_ros {

void PlannerNode::advertiseObjectInterfaces() {
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  set_instance_srv_ = pnh_.advertiseService("set_instance", &PlannerNode::onSetInstance, this);
  // A queue of one: a message newer than the one waiting replaces it. The timer shows the
  // latest at most objects_rate times a second, so a fast perception node cannot flood the node.
  objects_sub_ = pnh_.subscribe("objects", 1, &PlannerNode::onObjects, this);
  objects_timer_ =
      nh_.createWallTimer(ros::WallDuration(1.0 / params_.objects_rate), &PlannerNode::onObjectsTimer, this);
}

bool PlannerNode::placeShelf() {
  if (params_.shelf_frame.empty()) return true;
  const std::string& base = config_.robot.base_link;
  std::string why;
  try {
    const geometry_msgs::TransformStamped shelf =
        tf_buffer_.lookupTransform(base, params_.shelf_frame, ros::Time(0), ros::Duration(kShelfLookupSeconds));
    if (shelfOffset(shelf.transform, shelf_offset_, why)) {
      config_.scene = config_.scene.movedBy(shelf_offset_);
      ROS_INFO(
          "planner_node: the shelf placed where ~shelf_frame '%s' stands: (%.4f, %.4f, %.4f) m from the scene file",
          params_.shelf_frame.c_str(), shelf_offset_.x(), shelf_offset_.y(), shelf_offset_.z());
      return true;
    }
  } catch (const tf2::TransformException& e) {
    why = "no transform from '" + params_.shelf_frame + "' to '" + base + "' within " +
          std::to_string(static_cast<int>(kShelfLookupSeconds)) + " s: " + e.what();
  }
  ROS_FATAL("planner_node: ~shelf_frame: %s", why.c_str());
  return false;
}

shelf::Instance PlannerNode::instanceFromFile(const std::string& path) const {
  shelf::Instance instance = shelf::loadInstance(path, scene_.movedBy(-shelf_offset_));
  for (shelf::ObjectSpec& o : instance.objects) {
    o.start += shelf_offset_.head<2>();
    o.goal += shelf_offset_.head<2>();
  }
  return instance;
}

bool PlannerNode::messageInstance(const shelf_rearrangement::ShelfObjects& msg, const std::string& source,
                                  shelf::Instance& instance, std::string& why) {
  const std::string& planning = config_.robot.base_link;
  const std::string& frame = msg.header.frame_id.empty() ? planning : msg.header.frame_id;
  geometry_msgs::Transform to_planning;
  to_planning.rotation.w = 1.0;
  if (frame != planning) {
    try {
      // Stamp 0 takes the latest transform; a stamp the buffer no longer (or not yet) covers fails.
      to_planning =
          tf_buffer_.lookupTransform(planning, frame, msg.header.stamp, ros::Duration(params_.transform_timeout))
              .transform;
    } catch (const tf2::TransformException& e) {
      why = source + ": no transform from '" + frame + "' to '" + planning + "': " + e.what();
      return false;
    }
  }
  try {
    instance = toInstance(msg, to_planning, scene_, source);
  } catch (const std::exception& e) {  // InputError: the source and the object at fault
    why = e.what();
    return false;
  }
  return true;
}

bool PlannerNode::onSetInstance(shelf_rearrangement::SetInstance::Request& req,
                                shelf_rearrangement::SetInstance::Response& res) {
  res.objects = 0;
  if (busy(res.message)) return res.success = false, true;
  shelf::Instance instance;
  res.success = messageInstance(req.objects, "set_instance", instance, res.message);
  if (!res.success) {
    ROS_WARN("planner_node: set_instance: %s", res.message.c_str());
    return true;
  }
  res.objects = instance.size();
  res.message = "showing " + std::to_string(res.objects) + " objects from set_instance";
  setInstance(std::move(instance));
  return true;
}

void PlannerNode::onObjects(const shelf_rearrangement::ShelfObjects::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(objects_mutex_);
  pending_objects_ = msg;
}

void PlannerNode::onObjectsTimer(const ros::WallTimerEvent&) {
  shelf_rearrangement::ShelfObjects::ConstPtr msg;
  {
    std::lock_guard<std::mutex> lock(objects_mutex_);
    msg.swap(pending_objects_);
  }
  std::string why;
  // While a plan runs or plays back its instance stays shown; newer messages will come.
  if (!msg || busy(why) || playingBack()) return;
  shelf::Instance instance;
  if (!messageInstance(*msg, "objects", instance, why)) {
    ROS_WARN_THROTTLE(5.0, "planner_node: objects: %s", why.c_str());
    return;
  }
  setInstance(std::move(instance));
}

bool PlannerNode::playingBack() {
  std::lock_guard<std::mutex> lock(mutex_);
  return playing_;
}

void PlannerNode::publishObjectFrames() {
  if (!has_instance_ || !tf_broadcaster_) return;
  fillObjectFrames(scene_, instance_, state_.objects, config_.robot.base_link, ros::Time::now(), object_frames_);
  tf_broadcaster_->sendTransform(object_frames_);
}

}  // namespace shelf_ros
