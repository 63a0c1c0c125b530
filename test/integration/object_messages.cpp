// Integration test of instances from messages against a real master, with a measured shelf
// (~shelf_frame, a static transform from the base link this test publishes, which the node moves
// its scene to): ShelfObjects in a camera frame (another static transform) planned through
// ~rearrange and shown through ~set_instance and ~objects where they stand in the shelf frame;
// the markers and editor handles in the base link at the shelf's place; a frame TF does not know
// and bad objects rejected with clear messages (the same as for a file); the object_<id> frames,
// the carried one moving during playback.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/InteractiveMarkerInit.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <cmath>
#include <mutex>

#include "planner_client.h"
#include "shelf_rearrangement/LoadInstance.h"
#include "shelf_rearrangement/RearrangeAction.h"
#include "shelf_rearrangement/SetInstance.h"
#include "shelf_rearrangement/ShelfObjects.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/task/config.h"

namespace {

using Client = actionlib::SimpleActionClient<shelf_rearrangement::RearrangeAction>;

constexpr const char* kCamera = "test_camera";

// The measured shelf's pose in the robot's base link: 1 cm to the right of where the scene file
// has it and 2 mm higher (the planner's shelf stays axis-aligned with the base).
Eigen::Isometry3d shelfInBase() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.0, -0.01, 0.002);
  return t;
}

// The camera's pose in the base link: off to the side, above, turned about two axes.
Eigen::Isometry3d cameraInBase() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.4, -0.3, 0.9);
  t.linear() =
      (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return t;
}

// The camera's pose in the shelf frame, through the base link as TF chains them.
Eigen::Isometry3d cameraInShelf() { return shelfInBase().inverse() * cameraInBase(); }

geometry_msgs::Point point(const Eigen::Vector3d& p) {
  geometry_msgs::Point out;
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
  return out;
}

// `child`'s pose in `parent` as the static transform TF keeps.
geometry_msgs::TransformStamped staticTransform(const std::string& parent, const std::string& child,
                                                const Eigen::Isometry3d& child_in_parent) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = parent;
  t.child_frame_id = child;
  const Eigen::Quaterniond q(child_in_parent.rotation());
  t.transform.translation.x = child_in_parent.translation().x();
  t.transform.translation.y = child_in_parent.translation().y();
  t.transform.translation.z = child_in_parent.translation().z();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

// `instance` as a message in `frame`, whose pose in the shelf frame is `frame_in_shelf`; the
// first object's goal by cell (when it has one), the others' by position.
shelf_rearrangement::ShelfObjects toMessage(const shelf::Instance& instance, const std::string& frame,
                                            const Eigen::Isometry3d& frame_in_shelf, double z) {
  shelf_rearrangement::ShelfObjects msg;
  msg.header.frame_id = frame;
  const Eigen::Isometry3d shelf_to_frame = frame_in_shelf.inverse();
  for (std::size_t k = 0; k < instance.objects.size(); ++k) {
    const shelf::ObjectSpec& o = instance.objects[k];
    shelf_rearrangement::ShelfObject m;
    m.id = o.id;
    m.position = point(shelf_to_frame * Eigen::Vector3d(o.start.x(), o.start.y(), z));
    m.has_goal_cell = k == 0 && o.goal_cell >= 0;
    m.goal_cell = o.goal_cell;
    m.goal_position = point(shelf_to_frame * Eigen::Vector3d(o.goal.x(), o.goal.y(), z));
    msg.objects.push_back(m);
  }
  return msg;
}

// An instance file's objects as given (no checks): for the bad instances.
shelf::Instance rawInstance(const std::vector<std::array<double, 5>>& rows) {
  shelf::Instance inst;
  for (const auto& r : rows) {
    shelf::ObjectSpec o;
    o.id = static_cast<int>(r[0]);
    o.start = {r[1], r[2]};
    o.goal = {r[3], r[4]};
    inst.objects.push_back(o);
  }
  return inst;
}

// What follows the source in an InputError's text ("<source>: <key>: <what>").
std::string afterSource(const std::string& message) {
  const std::size_t colon = message.find(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

class ObjectMessages : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string scene_file;
    ros::param::get("~scene_file", scene_file);
    config_ = new shelf::Config(shelf::loadConfig(scene_file));
    scene_ = &config_->scene;
    broadcaster_ = new tf2_ros::StaticTransformBroadcaster();
    ros::param::get("~shelf_frame", shelf_frame_);
    ASSERT_NE(shelf_frame_, config_->robot.base_link) << "the test places the shelf in a frame of its own";
    broadcaster_->sendTransform({staticTransform(config_->robot.base_link, shelf_frame_, shelfInBase()),
                                 staticTransform(config_->robot.base_link, kCamera, cameraInBase())});
    tf_buffer_ = new tf2_ros::Buffer();
    tf_listener_ = new tf2_ros::TransformListener(*tf_buffer_);
    ASSERT_TRUE(shelf_test::waitForPlannerReady(600)) << "planner_node never became ready";
    ASSERT_TRUE(tf_buffer_->canTransform(shelf_frame_, kCamera, ros::Time(0), ros::Duration(30)));
  }
  static void TearDownTestSuite() {
    delete tf_listener_;
    delete tf_buffer_;
    delete broadcaster_;
    delete config_;
    scene_ = nullptr;
  }

  // object_<id>'s position in the shelf frame, once TF has it within 1 mm of `expected`
  // (NaN when it never has: the node broadcasts at 30 Hz, so 30 s only bound a broken node).
  static Eigen::Vector3d objectFrame(int id, const Eigen::Vector3d& expected) {
    Eigen::Vector3d at = Eigen::Vector3d::Constant(std::nan(""));
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(30);
    while (!((at - expected).norm() <= 1e-3) && ros::WallTime::now() < until) {
      at = lookup(id);
      ros::WallDuration(0.05).sleep();
    }
    return at;
  }
  static Eigen::Vector3d lookup(int id) {
    try {
      const auto t =
          tf_buffer_->lookupTransform(shelf_frame_, "object_" + std::to_string(id), ros::Time(0), ros::Duration(0.5));
      return {t.transform.translation.x, t.transform.translation.y, t.transform.translation.z};
    } catch (const tf2::TransformException&) {
      return Eigen::Vector3d::Constant(std::nan(""));
    }
  }
  static Eigen::Vector3d standing(const Eigen::Vector2d& xy) { return {xy.x(), xy.y(), scene_->objectCenterZ()}; }
  // Every object's frame stands at its start.
  static void expectObjectFramesAtStarts(const shelf::Instance& instance) {
    for (const shelf::ObjectSpec& o : instance.objects) {
      const Eigen::Vector3d at = objectFrame(o.id, standing(o.start));
      EXPECT_NEAR((at - standing(o.start)).norm(), 0.0, 1e-3) << "object_" << o.id;
    }
  }

  static shelf::Config* config_;
  static const shelf::Scene* scene_;
  static std::string shelf_frame_;
  static tf2_ros::StaticTransformBroadcaster* broadcaster_;
  static tf2_ros::Buffer* tf_buffer_;
  static tf2_ros::TransformListener* tf_listener_;
};
shelf::Config* ObjectMessages::config_ = nullptr;
const shelf::Scene* ObjectMessages::scene_ = nullptr;
std::string ObjectMessages::shelf_frame_;
tf2_ros::StaticTransformBroadcaster* ObjectMessages::broadcaster_ = nullptr;
tf2_ros::Buffer* ObjectMessages::tf_buffer_ = nullptr;
tf2_ros::TransformListener* ObjectMessages::tf_listener_ = nullptr;

}  // namespace

// A goal whose objects are given in the camera frame is planned at their positions in the
// shelf frame: the same plan as for the drawn instance they came from; the object frames
// stand where the objects do; during playback the carried one moves with the gripper.
TEST_F(ObjectMessages, GoalInACameraFrameIsPlannedAtTheTransformedPositions) {
  const shelf::Instance drawn = shelf::generateInstance(*scene_, 6, 2);
  shelf_rearrangement::RearrangeGoal goal;
  goal.objects = toMessage(drawn, kCamera, cameraInShelf(), 0.3);
  goal.method = "CIRS";
  goal.time_limit = 120;
  Client client("/planner_node/rearrange", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(300)));
  ASSERT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << client.getState().getText();
  const auto result = client.getResult();
  ASSERT_TRUE(result->success) << result->message;
  EXPECT_EQ(result->objects, 6);

  expectObjectFramesAtStarts(drawn);
  const auto srv = shelf_test::callPlan(shelf_test::drawnRequest(6, 2, 120));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.order, result->order) << "not the plan of the instance the message came from";

  // Playback: the first object moved leaves where it stood, off the shelf positions, with the gripper.
  ASSERT_FALSE(result->order.empty());
  const int carried = result->order.front();
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  for (const shelf::ObjectSpec& o : drawn.objects)
    if (o.id == carried) start = o.start;
  std_srvs::Trigger exec;
  ASSERT_TRUE(ros::service::call("/planner_node/execute", exec));
  ASSERT_TRUE(exec.response.success) << exec.response.message;
  double playback_rate = 1.0;
  ros::param::get("/planner_node/playback_rate", playback_rate);
  const double playback = srv.response.execution_seconds / playback_rate;
  double farthest = 0.0;
  int lifted = 0;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(playback + 5.0);
  while (ros::WallTime::now() < until) {
    const Eigen::Vector3d at = lookup(carried);
    if (at.allFinite()) {
      farthest = std::max(farthest, (at - standing(start)).norm());
      lifted += std::abs(at.z() - scene_->objectCenterZ()) > 1e-3 || (at.head<2>() - start).norm() > 1e-3;
    }
    ros::WallDuration(0.02).sleep();
  }
  std::printf("[objects] object_%d moved up to %.3f m from where it stood during playback (%d samples away)\n", carried,
              farthest, lifted);
  EXPECT_GT(farthest, 0.02) << "object_" << carried << " never moved during playback";
}

// ~set_instance shows objects given in the camera frame where they are in the shelf frame.
TEST_F(ObjectMessages, SetInstanceInACameraFrameShowsTheTransformedPositions) {
  const shelf::Instance drawn = shelf::generateInstance(*scene_, 4, 5);
  shelf_rearrangement::SetInstance srv;
  srv.request.objects = toMessage(drawn, kCamera, cameraInShelf(), -0.2);
  ASSERT_TRUE(ros::service::call("/planner_node/set_instance", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.objects, 4);
  expectObjectFramesAtStarts(drawn);
}

// The scene's markers and the editor's handles are in the base link, the shelf where TF puts
// it, the objects of a message in the camera frame at their positions there.
TEST_F(ObjectMessages, TheShelfAndTheObjectsAreShownWhereTfPutsThem) {
  struct Latest {
    std::mutex m;
    visualization_msgs::MarkerArray scene;
    visualization_msgs::InteractiveMarkerInit handles;
  } latest;
  ros::NodeHandle nh;
  const ros::Subscriber scene_sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "/planner_node/scene", 10, [&](const visualization_msgs::MarkerArray::ConstPtr& a) {
        std::lock_guard<std::mutex> l(latest.m);
        latest.scene = *a;
      });
  const ros::Subscriber handles_sub = nh.subscribe<visualization_msgs::InteractiveMarkerInit>(
      "/planner_node/editor/update_full", 10, [&](const visualization_msgs::InteractiveMarkerInit::ConstPtr& h) {
        std::lock_guard<std::mutex> l(latest.m);
        latest.handles = *h;
      });
  const shelf::Instance drawn = shelf::generateInstance(*scene_, 5, 9);
  shelf_rearrangement::SetInstance srv;
  srv.request.objects = toMessage(drawn, kCamera, cameraInShelf(), 0.1);
  ASSERT_TRUE(ros::service::call("/planner_node/set_instance", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;

  // Each object's marker and handle stand at its start, moved with the shelf (1 µm: the
  // transforms' rounding).
  const Eigen::Vector2d shelf_offset = shelfInBase().translation().head<2>();
  const auto standsAt = [&](const geometry_msgs::Pose& p, const Eigen::Vector2d& xy) {
    return std::hypot(p.position.x - xy.x() - shelf_offset.x(), p.position.y - xy.y() - shelf_offset.y()) < 1e-6;
  };
  const auto showsDrawn = [&] {
    std::lock_guard<std::mutex> l(latest.m);
    int found = 0;
    for (const shelf::ObjectSpec& o : drawn.objects) {
      for (const auto& mk : latest.scene.markers)
        found += mk.ns == "objects" && mk.id == o.id && standsAt(mk.pose, o.start);
      for (const auto& h : latest.handles.markers)
        found += h.name == "object_" + std::to_string(o.id) && standsAt(h.pose, o.start);
    }
    return found == 2 * drawn.size();
  };
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(30);  // bounds a broken node only
  while (!showsDrawn() && ros::WallTime::now() < until) ros::WallDuration(0.05).sleep();
  ASSERT_TRUE(showsDrawn()) << "the scene and handles never showed the objects where the shelf stands";
  std::lock_guard<std::mutex> l(latest.m);
  const std::string& base = config_->robot.base_link;
  int boxes = 0;
  for (const auto& mk : latest.scene.markers) {
    EXPECT_EQ(mk.header.frame_id, base) << mk.ns << " " << mk.id;
    if (mk.ns != "shelf" || mk.action != visualization_msgs::Marker::ADD) continue;
    const Eigen::Vector3d at(mk.pose.position.x, mk.pose.position.y, mk.pose.position.z);
    ASSERT_LT(static_cast<std::size_t>(mk.id), scene_->obstacles.size());
    EXPECT_LT((at - shelfInBase() * scene_->obstacles[mk.id].center).norm(), 1e-9) << scene_->obstacles[mk.id].name;
    ++boxes;
  }
  EXPECT_EQ(boxes, static_cast<int>(scene_->obstacles.size()));
  for (const auto& handle : latest.handles.markers) EXPECT_EQ(handle.header.frame_id, base) << handle.name;
}

// The latest message on ~objects becomes the instance shown.
TEST_F(ObjectMessages, StreamedObjectsBecomeTheInstanceShown) {
  shelf::Instance drawn = shelf::generateInstance(*scene_, 3, 7);
  for (shelf::ObjectSpec& o : drawn.objects) o.id += 100;  // ids no earlier test used
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<shelf_rearrangement::ShelfObjects>("/planner_node/objects", 1);
  const shelf_rearrangement::ShelfObjects msg = toMessage(drawn, kCamera, cameraInShelf(), 0.0);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(30);
  while (!(lookup(drawn.objects[0].id) - standing(drawn.objects[0].start)).allFinite() &&
         ros::WallTime::now() < until) {
    pub.publish(msg);
    ros::WallDuration(0.1).sleep();
  }
  expectObjectFramesAtStarts(drawn);
}

// A frame TF does not know: a clear error from ~set_instance and an aborted goal.
TEST_F(ObjectMessages, AFrameWithoutTransformIsAClearError) {
  shelf_rearrangement::SetInstance srv;
  srv.request.objects = toMessage(shelf::generateInstance(*scene_, 3, 1), "no_such_frame", cameraInShelf(), 0.0);
  ASSERT_TRUE(ros::service::call("/planner_node/set_instance", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("no transform from 'no_such_frame' to '" + config_->robot.base_link + "'"),
            std::string::npos)
      << srv.response.message;

  Client client("/planner_node/rearrange", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  shelf_rearrangement::RearrangeGoal goal;
  goal.objects = srv.request.objects;
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(client.getResult()->message.find("no transform from 'no_such_frame'"), std::string::npos)
      << client.getResult()->message;
}

// Objects that overlap or stand outside the shelf: the same message as for the file with them
// (a file's positions are in the shelf frame, so the message's are too).
TEST_F(ObjectMessages, BadObjectsGetTheMessagesOfABadFile) {
  std::string folder;
  ros::param::get("~bad_instances", folder);
  const std::vector<std::pair<std::string, shelf::Instance>> cases = {
      {"overlapping.yaml", rawInstance({{2, 1.0, 0.0, 0.89, -0.605}, {5, 1.04, 0.02, 0.89, -0.365}})},
      {"outside_shelf.yaml", rawInstance({{0, 1.0, 0.0, 0.89, -0.605}, {7, 0.80, 0.2, 0.89, -0.365}})}};
  for (const auto& [file, instance] : cases) {
    shelf_rearrangement::LoadInstance load;
    load.request.instance_file = folder + "/" + file;
    ASSERT_TRUE(ros::service::call("/planner_node/load_instance", load));
    ASSERT_FALSE(load.response.success) << file;
    shelf_rearrangement::SetInstance set;
    set.request.objects = toMessage(instance, shelf_frame_, Eigen::Isometry3d::Identity(), 0.0);
    ASSERT_TRUE(ros::service::call("/planner_node/set_instance", set));
    EXPECT_FALSE(set.response.success) << file;
    std::printf("[objects] %s: file: %s | message: %s\n", file.c_str(), load.response.message.c_str(),
                set.response.message.c_str());
    EXPECT_EQ(afterSource(set.response.message), afterSource(load.response.message)) << file;
    EXPECT_EQ(set.response.message.rfind("set_instance: ", 0), 0u) << set.response.message;
  }
}
