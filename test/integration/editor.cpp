// Integration test of the RViz editor against a real master, driven as RViz drives it: feedback
// on the marker server's feedback topic. An accepted drag moves the object in the scene; a drag
// onto another object or out of the shelf is refused (the object stays, its handle red); the
// context menu's Remove object, New random instance and Plan change what the scene shows.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>
#include <visualization_msgs/InteractiveMarkerInit.h>
#include <visualization_msgs/MarkerArray.h>

#include <functional>
#include <mutex>
#include <string>

#include "planner_client.h"
#include "shelf_rearrangement/GenerateInstance.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/task/config.h"
#include "shelf_rearrangement/util/input_error.h"

namespace {

using visualization_msgs::InteractiveMarker;
using visualization_msgs::InteractiveMarkerFeedback;
using visualization_msgs::Marker;

const char kServer[] = "/planner_node/editor";

// The latest scene and the latest complete set of handles.
struct Listener {
  std::mutex m;
  visualization_msgs::MarkerArray scene;
  visualization_msgs::InteractiveMarkerInit handles;
  void onScene(const visualization_msgs::MarkerArray& a) {
    std::lock_guard<std::mutex> l(m);
    scene = a;
  }
  void onHandles(const visualization_msgs::InteractiveMarkerInit& h) {
    std::lock_guard<std::mutex> l(m);
    handles = h;
  }
};

const Marker* findMarker(const visualization_msgs::MarkerArray& a, const std::string& ns, int id) {
  for (const auto& mk : a.markers)
    if (mk.ns == ns && mk.id == id && mk.action == Marker::ADD) return &mk;
  return nullptr;
}

int countMarkers(const visualization_msgs::MarkerArray& a, const std::string& ns) {
  int n = 0;
  for (const auto& mk : a.markers) n += mk.ns == ns && mk.action == Marker::ADD;
  return n;
}

const InteractiveMarker* findHandle(const visualization_msgs::InteractiveMarkerInit& h, int id) {
  for (const auto& im : h.markers)
    if (im.name == "object_" + std::to_string(id)) return &im;
  return nullptr;
}

bool near(const geometry_msgs::Point& p, const Eigen::Vector2d& xy) {
  return std::abs(p.x - xy.x()) < 1e-6 && std::abs(p.y - xy.y()) < 1e-6;
}

std::string statusText(const visualization_msgs::MarkerArray& a) {
  const Marker* status = findMarker(a, "status", 0);
  return status ? status->text : "";
}

class Editor : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string scene_file;
    ros::NodeHandle("~").param<std::string>("scene_file", scene_file, shelf::defaultScenePath());
    scene = shelf::loadConfig(scene_file).scene;
    scene_sub = nh.subscribe("/planner_node/scene", 10, &Listener::onScene, &listener);
    handles_sub = nh.subscribe(std::string(kServer) + "/update_full", 10, &Listener::onHandles, &listener);
    feedback_pub = nh.advertise<InteractiveMarkerFeedback>(std::string(kServer) + "/feedback", 10);
    ASSERT_TRUE(ros::service::waitForService("/planner_node/generate_instance", ros::Duration(30)));
    ASSERT_TRUE(waitFor([this] { return feedback_pub.getNumSubscribers() > 0; })) << "no feedback subscriber";
  }

  // True once `done` holds (checked under the listener's lock), false after a generous deadline
  // that only bounds how long a broken node hangs the test.
  bool waitFor(const std::function<bool()>& done, double seconds = 30.0) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < until) {
      {
        std::lock_guard<std::mutex> l(listener.m);
        if (done()) return true;
      }
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }

  // Shows the instance drawn from (objects, seed) and waits for its scene and handles.
  shelf::Instance show(int objects, int seed) {
    shelf_rearrangement::GenerateInstance srv;
    srv.request.objects = objects;
    srv.request.seed = seed;
    EXPECT_TRUE(ros::service::call("/planner_node/generate_instance", srv));
    EXPECT_TRUE(srv.response.success) << srv.response.message;
    const shelf::Instance instance = shelf::generateInstance(scene, objects, seed);
    EXPECT_TRUE(waitFor([&] { return shows(instance); })) << "scene and handles never showed " << instance.source;
    return instance;
  }

  // The scene's objects and the handles stand at the instance's starts (listener lock held).
  bool shows(const shelf::Instance& instance) {
    if (countMarkers(listener.scene, "objects") != instance.size()) return false;
    if (static_cast<int>(listener.handles.markers.size()) != instance.size()) return false;
    for (const shelf::ObjectSpec& o : instance.objects) {
      const Marker* object = findMarker(listener.scene, "objects", o.id);
      const InteractiveMarker* handle = findHandle(listener.handles, o.id);
      if (!object || !handle || !near(object->pose.position, o.start) || !near(handle->pose.position, o.start))
        return false;
    }
    return true;
  }

  void send(uint8_t event, int id, const Eigen::Vector2d& xy, uint32_t menu_entry = 0) {
    InteractiveMarkerFeedback f;
    f.header.frame_id = "base_link";
    f.client_id = "/editor_test";
    f.marker_name = "object_" + std::to_string(id);
    f.control_name = "move_on_floor";
    f.event_type = event;
    f.pose.position.x = xy.x();
    f.pose.position.y = xy.y();
    f.pose.position.z = scene.objectCenterZ();
    f.pose.orientation.w = 1.0;
    f.menu_entry_id = menu_entry;
    feedback_pub.publish(f);
  }

  void drag(int id, const Eigen::Vector2d& xy) {
    send(InteractiveMarkerFeedback::POSE_UPDATE, id, xy);
    send(InteractiveMarkerFeedback::MOUSE_UP, id, xy);
  }

  // Selects the menu entry titled `title` on object `id`'s handle.
  void select(int id, const std::string& title) {
    uint32_t entry = 0;
    {
      std::lock_guard<std::mutex> l(listener.m);
      const InteractiveMarker* handle = findHandle(listener.handles, id);
      ASSERT_NE(handle, nullptr);
      for (const auto& e : handle->menu_entries)
        if (e.title == title) entry = e.id;
    }
    ASSERT_NE(entry, 0u) << "no menu entry " << title;
    send(InteractiveMarkerFeedback::MENU_SELECT, id, Eigen::Vector2d::Zero(), entry);
  }

  // A place for object `index` where the library's checks accept it.
  Eigen::Vector2d freeSpot(const shelf::Instance& instance, int index) {
    for (int c = 0; c < scene.grid.size(); ++c) {
      shelf::Instance moved = instance;
      moved.objects[index].start = scene.grid.center(c);
      try {
        shelf::validateInstance(moved, scene);
        return moved.objects[index].start;
      } catch (const shelf::InputError&) {
      }
    }
    ADD_FAILURE() << "no free spot";
    return instance.objects[index].start;
  }

  ros::NodeHandle nh;
  shelf::Scene scene;
  Listener listener;
  ros::Subscriber scene_sub, handles_sub;
  ros::Publisher feedback_pub;
};

TEST_F(Editor, DragMovesTheObjectAndARefusedDragLeavesItRed) {
  shelf::Instance instance = show(6, 4);
  const int id = instance.objects[0].id;
  const Eigen::Vector2d spot = freeSpot(instance, 0);
  drag(id, spot);
  instance.objects[0].start = spot;
  ASSERT_TRUE(waitFor([&] { return shows(instance); })) << "the accepted drag did not move object " << id;
  {
    std::lock_guard<std::mutex> l(listener.m);
    const Marker& body = findHandle(listener.handles, id)->controls.at(0).markers.at(0);
    EXPECT_LT(body.color.r, 1.0f) << "an accepted handle is not red";
  }

  const struct {
    Eigen::Vector2d to;
    std::string finding;
  } refusals[] = {{instance.objects[1].start, "overlaps object id"},
                  {Eigen::Vector2d(scene.interior_max.x() + 0.3, 0.0), "outside the shelf"}};
  for (const auto& refusal : refusals) {
    drag(id, refusal.to);
    ASSERT_TRUE(waitFor([&] { return statusText(listener.scene).find(refusal.finding) != std::string::npos; }))
        << "no refusal naming '" << refusal.finding << "'";
    std::lock_guard<std::mutex> l(listener.m);
    EXPECT_EQ(statusText(listener.scene).rfind("refused: ", 0), 0u) << statusText(listener.scene);
    EXPECT_TRUE(shows(instance)) << "a refused drag moved an object";
    const InteractiveMarker* handle = findHandle(listener.handles, id);
    ASSERT_NE(handle, nullptr);
    EXPECT_TRUE(near(handle->pose.position, spot)) << "the refused handle is not back at its object";
    const Marker& body = handle->controls.at(0).markers.at(0);
    EXPECT_FLOAT_EQ(body.color.r, 1.0f);
    EXPECT_FLOAT_EQ(body.color.g, 0.0f);
    EXPECT_FLOAT_EQ(body.color.b, 0.0f);
  }
}

TEST_F(Editor, MenuRemovesAnObjectAndDrawsANewInstance) {
  shelf::Instance instance = show(6, 5);
  const int removed = instance.objects[2].id;
  select(removed, "Remove object");
  instance.objects.erase(instance.objects.begin() + 2);
  ASSERT_TRUE(waitFor([&] { return shows(instance); })) << "Remove object did not remove object " << removed;
  {
    std::lock_guard<std::mutex> l(listener.m);
    EXPECT_EQ(findMarker(listener.scene, "objects", removed), nullptr);
    EXPECT_EQ(findMarker(listener.scene, "goals", removed), nullptr);
  }

  // New random instance: as many objects as shown, the seed after the node's ~seed (1).
  select(instance.objects[0].id, "New random instance");
  const shelf::Instance drawn = shelf::generateInstance(scene, 5, 2);
  ASSERT_TRUE(waitFor([&] { return shows(drawn); })) << "New random instance did not show " << drawn.source;
}

TEST_F(Editor, MenuPlanDrawsEveryActionAndTheStatus) {
  ASSERT_TRUE(shelf_test::waitForPlannerReady(540.0)) << "planner_node never became ready";
  const shelf::Instance instance = show(4, 1);
  select(instance.objects[0].id, "Plan");
  ASSERT_TRUE(waitFor([&] { return countMarkers(listener.scene, "plan_moves") > 0; }, 300.0))
      << "no plan drawn; status: " << statusText(listener.scene);
  std::lock_guard<std::mutex> l(listener.m);
  const int actions = countMarkers(listener.scene, "plan_moves");
  EXPECT_GE(actions, instance.size());
  EXPECT_EQ(countMarkers(listener.scene, "plan_labels"), actions);
  const std::string status = statusText(listener.scene);
  EXPECT_NE(status.find(std::to_string(actions) + " actions"), std::string::npos) << status;
  EXPECT_NE(status.find("buffers"), std::string::npos) << status;
  EXPECT_NE(status.find("executes in"), std::string::npos) << status;
  for (int k = 1; k <= actions; ++k) {
    const Marker* label = findMarker(listener.scene, "plan_labels", k);
    ASSERT_NE(label, nullptr) << "no label for action " << k;
    EXPECT_EQ(label->text.rfind(std::to_string(k) + ": #", 0), 0u) << label->text;
  }
}

}  // namespace
