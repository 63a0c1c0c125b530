#include "instance_editor.h"

#include <utility>

#include "editor_markers.h"
#include "instance_edits.h"

namespace shelf_ros {
namespace {

using visualization_msgs::InteractiveMarkerFeedback;

Eigen::Vector2d floorPoint(const geometry_msgs::Pose& pose) { return {pose.position.x, pose.position.y}; }

}  // namespace

InstanceEditor::InstanceEditor(ros::NodeHandle nh, const std::string& topic_ns, const shelf::Scene& scene,
                               std::string frame_id, Callbacks callbacks)
    : scene_(scene), frame_id_(std::move(frame_id)), callbacks_(std::move(callbacks)), server_(topic_ns) {
  publish_timer_ = nh.createWallTimer(ros::WallDuration(0.1), &InstanceEditor::publishIfChanged, this);
}

void InstanceEditor::show(const shelf::Instance& instance) {
  std::lock_guard<std::mutex> lock(mutex_);
  instance_ = instance;
  red_ids_.clear();
  changed_ = true;
}

// Runs on a timer, never under the node's lock: the server's lock is taken with no other held.
void InstanceEditor::publishIfChanged(const ros::WallTimerEvent&) {
  shelf::Instance instance;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!changed_) return;
    instance = instance_;
    changed_ = false;
  }
  server_.clear();
  for (const shelf::ObjectSpec& o : instance.objects) {
    server_.insert(objectHandle(scene_, o, o.start, false, frame_id_),
                   [this](const Feedback& feedback) { onFeedback(feedback); });
  }
  server_.applyChanges();
}

void InstanceEditor::onFeedback(const Feedback& feedback) {
  const int id = handleObjectId(feedback->marker_name);
  if (id < 0) return;
  switch (feedback->event_type) {
    case InteractiveMarkerFeedback::POSE_UPDATE: onDrag(id, floorPoint(feedback->pose)); break;
    case InteractiveMarkerFeedback::MOUSE_UP: onDrop(id, floorPoint(feedback->pose)); break;
    case InteractiveMarkerFeedback::MENU_SELECT: onMenu(id, feedback->menu_entry_id); break;
    default: break;
  }
}

int InstanceEditor::indexOf(int id) const {
  for (int k = 0; k < instance_.size(); ++k)
    if (instance_.objects[k].id == id) return k;
  return -1;
}

// While dragging, the handle turns red where a drop would be refused and back when it is not.
void InstanceEditor::onDrag(int id, const Eigen::Vector2d& xy) {
  bool refused = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const int index = indexOf(id);
    if (index < 0) return;
    shelf::Instance moved = instance_;
    std::string why;
    refused = !moveObject(scene_, index, xy, moved, why);
    const bool flipped = refused ? red_ids_.insert(id).second : red_ids_.erase(id) > 0;
    if (!flipped) return;
  }
  setHandle(id, xy, refused);
}

void InstanceEditor::onDrop(int id, const Eigen::Vector2d& xy) {
  std::string why;
  shelf::Instance edited;
  bool moved = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const int index = indexOf(id);
    if (index < 0 || (instance_.objects[index].start - xy).norm() < 1e-9) return;  // gone, or a click
    edited = instance_;
    moved = moveObject(scene_, index, xy, edited, why);
  }
  if (!moved) return refuse(id, why);
  submit(edited, id);
}

void InstanceEditor::onMenu(int id, uint32_t entry) {
  std::string why;
  shelf::Instance edited;
  int index = -1;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    edited = instance_;
    index = indexOf(id);
  }
  switch (static_cast<EditorCommand>(entry)) {
    case EditorCommand::Plan: return callbacks_.plan();
    case EditorCommand::Execute: return callbacks_.execute();
    case EditorCommand::NewRandomInstance: return callbacks_.new_random_instance();
    case EditorCommand::AddObject:
      if (!addObject(scene_, edited, why)) return callbacks_.refused("Add object: " + why);
      return submit(edited, id);
    case EditorCommand::RemoveObject:
      if (!removeObject(scene_, index, edited, why)) return callbacks_.refused("Remove object: " + why);
      return submit(edited, id);
  }
}

void InstanceEditor::submit(const shelf::Instance& edited, int id) {
  std::string why;
  if (!callbacks_.edit(edited, why)) refuse(id, why);
}

void InstanceEditor::refuse(int id, const std::string& why) {
  Eigen::Vector2d start;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const int index = indexOf(id);
    if (index < 0) return callbacks_.refused(why);
    start = instance_.objects[index].start;
    red_ids_.insert(id);
  }
  setHandle(id, start, true);
  callbacks_.refused(why);
}

void InstanceEditor::setHandle(int id, const Eigen::Vector2d& xy, bool refused) {
  visualization_msgs::InteractiveMarker handle;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const int index = indexOf(id);
    if (index < 0) return;
    handle = objectHandle(scene_, instance_.objects[index], xy, refused, frame_id_);
  }
  server_.insert(handle);  // keeps the feedback callback given at the first insert
  server_.applyChanges();
}

}  // namespace shelf_ros
