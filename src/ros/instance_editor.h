#pragma once
// RViz as an editor of the instance: an interactive marker server with one handle per object
// (editor_markers.h). Dragging a handle on the shelf floor moves the object's start; a drop the
// library's instance checks refuse puts the handle back, red, and says why. The context menu
// asks the node to plan, execute or draw a new instance, or adds or removes an object. The node
// owns the instance: the editor hands it every accepted edit and shows what the node shows.
#include <interactive_markers/interactive_marker_server.h>
#include <ros/ros.h>

#include <Eigen/Core>
#include <functional>
#include <mutex>
#include <set>
#include <string>

#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf_ros {

class InstanceEditor {
 public:
  // What the node does for the editor. `edit` shows the edited instance, or returns false with
  // the reason (e.g. a plan is running); `refused` shows why an edit was refused.
  struct Callbacks {
    std::function<bool(const shelf::Instance& edited, std::string& why)> edit;
    std::function<void(const std::string& why)> refused;
    std::function<void()> plan, execute, new_random_instance;
  };

  // Serves the handles on `topic_ns` (<topic_ns>/update, <topic_ns>/feedback, ...) in `frame_id`.
  InstanceEditor(ros::NodeHandle nh, const std::string& topic_ns, const shelf::Scene& scene, std::string frame_id,
                 Callbacks callbacks);

  // The instance to edit from now on; its handles are published within a tenth of a second.
  // Takes only the editor's own lock, so the node may call it with its lock held.
  void show(const shelf::Instance& instance);

 private:
  using Feedback = visualization_msgs::InteractiveMarkerFeedbackConstPtr;

  void publishIfChanged(const ros::WallTimerEvent&);
  void onFeedback(const Feedback& feedback);
  // The handlers take the object's id, the handle's name: the index may change meanwhile.
  void onDrag(int id, const Eigen::Vector2d& xy);
  void onDrop(int id, const Eigen::Vector2d& xy);
  void onMenu(int id, uint32_t entry);
  int indexOf(int id) const;  // in instance_ (mutex_ held), -1 when it has no such object
  // Sends `edited` to the node; a refusal shows handle `id` red at its object's start.
  void submit(const shelf::Instance& edited, int id);
  void refuse(int id, const std::string& why);
  // Republishes handle `id` at `xy`, red when `refused`.
  void setHandle(int id, const Eigen::Vector2d& xy, bool refused);

  const shelf::Scene& scene_;
  const std::string frame_id_;
  const Callbacks callbacks_;
  // Its feedback callbacks run with the server's lock held: they may take mutex_ and the node's
  // lock, but the node never waits for the server while holding its own (show() only queues).
  interactive_markers::InteractiveMarkerServer server_;
  ros::WallTimer publish_timer_;

  std::mutex mutex_;          // guards the members below
  shelf::Instance instance_;  // as the node shows it
  bool changed_ = false;      // instance_ not yet published as handles
  std::set<int> red_ids_;     // objects whose handle is red: where it is dragged, or was dropped, is refused
};

}  // namespace shelf_ros
