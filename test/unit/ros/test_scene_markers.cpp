// The scene's markers built without a master: one per shelf box, object and goal, the grid and
// the status; buffers on real cells only; a held object drawn at its held pose.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "scene_markers.h"
#include "shelf_rearrangement/scene/instance.h"
#include "test_support.h"

using namespace shelf_ros;

namespace {

std::map<std::string, int> countByNamespace(const visualization_msgs::MarkerArray& a) {
  std::map<std::string, int> n;
  for (const auto& m : a.markers)
    if (m.action == visualization_msgs::Marker::ADD) ++n[m.ns];
  return n;
}

const visualization_msgs::Marker* find(const visualization_msgs::MarkerArray& a, const std::string& ns, int id) {
  for (const auto& m : a.markers)
    if (m.ns == ns && m.id == id) return &m;
  return nullptr;
}

}  // namespace

TEST(SceneMarkers, EveryPartOfTheSceneHasItsMarkers) {
  const shelf::Scene& scene = shelf::test::scene();
  const shelf::Instance instance = shelf::generateInstance(scene, 5, 1);
  SceneView v;
  v.scene = &scene;
  v.instance = &instance;
  v.buffer_cells = {2, -1, scene.grid.size()};  // one real cell, two that are not
  v.status = "ready";

  const visualization_msgs::MarkerArray a = buildSceneMarkers(v, true);
  ASSERT_FALSE(a.markers.empty());
  EXPECT_EQ(a.markers.front().action, visualization_msgs::Marker::DELETEALL);
  auto n = countByNamespace(a);
  EXPECT_EQ(n["shelf"], static_cast<int>(scene.obstacles.size()));
  EXPECT_EQ(n["objects"], 5);
  EXPECT_EQ(n["goals"], 5);
  EXPECT_EQ(n["grid"], 1);
  EXPECT_EQ(n["buffers"], 1);
  EXPECT_EQ(n["status"], 1);
  ASSERT_NE(find(a, "grid", 0), nullptr);
  EXPECT_EQ(static_cast<int>(find(a, "grid", 0)->points.size()), scene.grid.size());
  EXPECT_EQ(find(a, "status", 0)->text, "ready");
  for (const auto& m : a.markers) EXPECT_EQ(m.header.frame_id, "base_link");

  // No positions given: every object at its start.
  for (const shelf::ObjectSpec& o : instance.objects) {
    const visualization_msgs::Marker* m = find(a, "objects", o.id);
    ASSERT_NE(m, nullptr);
    EXPECT_DOUBLE_EQ(m->pose.position.x, o.start.x());
    EXPECT_DOUBLE_EQ(m->pose.position.y, o.start.y());
    EXPECT_DOUBLE_EQ(m->pose.position.z, scene.objectCenterZ());
  }
  EXPECT_EQ(buildSceneMarkers(v, false).markers.front().action, visualization_msgs::Marker::ADD);
}

TEST(SceneMarkers, ObjectsAreDrawnWhereThePlaybackPutsThem) {
  const shelf::Scene& scene = shelf::test::scene();
  const shelf::Instance instance = shelf::generateInstance(scene, 3, 2);
  SceneView v;
  v.scene = &scene;
  v.instance = &instance;
  for (const shelf::ObjectSpec& o : instance.objects) v.objects.positions.push_back(o.start);
  v.objects.positions[0] = scene.grid.center(4);
  v.objects.held = 2;
  v.objects.held_pose = Eigen::Isometry3d::Identity();
  v.objects.held_pose.translation() = Eigen::Vector3d(0.5, 0.1, 1.2);
  v.objects.held_pose.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();

  const visualization_msgs::MarkerArray a = buildSceneMarkers(v, false);
  const visualization_msgs::Marker* moved = find(a, "objects", instance.objects[0].id);
  ASSERT_NE(moved, nullptr);
  EXPECT_DOUBLE_EQ(moved->pose.position.x, scene.grid.center(4).x());
  EXPECT_DOUBLE_EQ(moved->pose.position.y, scene.grid.center(4).y());
  const visualization_msgs::Marker* held = find(a, "objects", instance.objects[2].id);
  ASSERT_NE(held, nullptr);
  EXPECT_DOUBLE_EQ(held->pose.position.z, 1.2);
  const Eigen::Quaterniond q(held->pose.orientation.w, held->pose.orientation.x, held->pose.orientation.y,
                             held->pose.orientation.z);
  EXPECT_TRUE(q.toRotationMatrix().isApprox(v.objects.held_pose.rotation(), 1e-9));
}

TEST(SceneMarkers, WithoutAnInstanceOnlyTheShelfGridAndStatus) {
  const shelf::Scene& scene = shelf::test::scene();
  SceneView v;
  v.scene = &scene;
  auto n = countByNamespace(buildSceneMarkers(v, false));
  EXPECT_EQ(n["objects"], 0);
  EXPECT_EQ(n["goals"], 0);
  EXPECT_EQ(n["shelf"], static_cast<int>(scene.obstacles.size()));
  EXPECT_EQ(n["grid"], 1);
  EXPECT_EQ(n["status"], 1);
}

TEST(SceneMarkers, ColumnColoursRunFromRedAlongTheHueWheel) {
  const auto first = columnColour(0, 7);
  EXPECT_FLOAT_EQ(first[0], 1.0f);
  EXPECT_FLOAT_EQ(first[1], 0.0f);
  EXPECT_FLOAT_EQ(first[2], 0.0f);
  const auto last = columnColour(6, 7);
  EXPECT_NE(last, first);
  const auto single = columnColour(0, 1);
  EXPECT_EQ(single, first);
}
