// The RViz editor's parts built without a master: its edits of an instance (the library's
// checks decide), its handles and menu, and the plan drawn numbered beside its playback.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "editor_markers.h"
#include "instance_edits.h"
#include "plan_markers.h"
#include "scene_markers.h"
#include "shelf_rearrangement/scene/instance.h"
#include "test_support.h"

using namespace shelf_ros;

namespace {

int count(const visualization_msgs::MarkerArray& a, const std::string& ns) {
  int n = 0;
  for (const auto& m : a.markers) n += m.ns == ns && m.action == visualization_msgs::Marker::ADD;
  return n;
}

// A free spot for object 0: the first grid cell centre where moving it there passes the checks.
Eigen::Vector2d freeSpot(const shelf::Scene& scene, const shelf::Instance& instance) {
  for (int c = 0; c < scene.grid.size(); ++c) {
    shelf::Instance copy = instance;
    std::string why;
    if (moveObject(scene, 0, scene.grid.center(c), copy, why)) return scene.grid.center(c);
  }
  ADD_FAILURE() << "no free cell for object 0";
  return instance.objects[0].start;
}

}  // namespace

TEST(InstanceEdits, MoveAcceptsAFreeSpotAndRefusesOverlapAndOutside) {
  const shelf::Scene& scene = shelf::test::scene();
  const shelf::Instance original = shelf::generateInstance(scene, 6, 3);
  shelf::Instance instance = original;
  std::string why;

  const Eigen::Vector2d spot = freeSpot(scene, instance);
  ASSERT_TRUE(moveObject(scene, 0, spot, instance, why)) << why;
  EXPECT_EQ(instance.objects[0].start, spot);
  EXPECT_EQ(instance.objects[1].start, original.objects[1].start);
  EXPECT_NE(instance.source.find("(edited)"), std::string::npos);

  const shelf::Instance before = instance;
  EXPECT_FALSE(moveObject(scene, 0, instance.objects[1].start, instance, why));
  EXPECT_NE(why.find("overlaps object id"), std::string::npos) << why;
  EXPECT_EQ(instance.objects[0].start, before.objects[0].start);

  const Eigen::Vector2d outside(scene.interior_max.x() + 0.2, 0.0);
  EXPECT_FALSE(moveObject(scene, 0, outside, instance, why));
  EXPECT_NE(why.find("outside the shelf"), std::string::npos) << why;
  EXPECT_EQ(instance.objects[0].start, before.objects[0].start);

  EXPECT_FALSE(moveObject(scene, 6, spot, instance, why));
  EXPECT_FALSE(moveObject(scene, -1, spot, instance, why));
}

TEST(InstanceEdits, AddTakesAFreeGoalAndPlaceAndRemoveKeepsTheLastObject) {
  const shelf::Scene& scene = shelf::test::scene();
  shelf::Instance instance = shelf::generateInstance(scene, 3, 1);
  std::string why;
  ASSERT_TRUE(addObject(scene, instance, why)) << why;
  ASSERT_EQ(instance.size(), 4);
  const shelf::ObjectSpec& added = instance.objects.back();
  EXPECT_EQ(added.id, 3);  // ids 0..2 and their goals are taken
  EXPECT_EQ(added.goal_cell, scene.goal_cells[3]);
  EXPECT_NO_THROW(shelf::validateInstance(instance, scene));

  ASSERT_TRUE(removeObject(scene, 1, instance, why)) << why;
  ASSERT_EQ(instance.size(), 3);
  EXPECT_EQ(instance.objects[1].id, 2);
  ASSERT_TRUE(addObject(scene, instance, why)) << why;
  EXPECT_EQ(instance.objects.back().id, 1);  // the freed id and goal come back first

  shelf::Instance one = shelf::generateInstance(scene, 1, 1);
  EXPECT_FALSE(removeObject(scene, 0, one, why));
  EXPECT_EQ(one.size(), 1);
  EXPECT_FALSE(removeObject(scene, 5, instance, why));

  const int goals = static_cast<int>(scene.goal_cells.size());
  shelf::Instance full = one;
  while (full.size() < goals && addObject(scene, full, why)) {
  }
  ASSERT_EQ(full.size(), goals) << why;  // the shelf has room for every goal's object
  EXPECT_FALSE(addObject(scene, full, why));
  EXPECT_EQ(why, "every goal of the scene has an object");
  EXPECT_EQ(full.size(), goals);
}

TEST(EditorMarkers, HandleMovesInTheFloorPlaneWithTheMenuAndTurnsRedWhenRefused) {
  const shelf::Scene& scene = shelf::test::scene();
  const shelf::Instance instance = shelf::generateInstance(scene, 2, 1);
  const shelf::ObjectSpec& o = instance.objects[1];
  const auto handle = objectHandle(scene, o, o.start, false, "base_link");
  EXPECT_EQ(handle.name, "object_1");
  EXPECT_EQ(handleObjectId(handle.name), 1);
  EXPECT_EQ(handleObjectId("object_"), -1);
  EXPECT_EQ(handleObjectId("object_2x"), -1);
  EXPECT_EQ(handleObjectId("robot"), -1);
  EXPECT_EQ(handle.header.frame_id, "base_link");
  EXPECT_DOUBLE_EQ(handle.pose.position.x, o.start.x());
  EXPECT_DOUBLE_EQ(handle.pose.position.y, o.start.y());
  EXPECT_DOUBLE_EQ(handle.pose.position.z, scene.objectCenterZ());
  ASSERT_EQ(handle.controls.size(), 1u);
  const auto& drag = handle.controls[0];
  EXPECT_EQ(drag.interaction_mode, visualization_msgs::InteractiveMarkerControl::MOVE_PLANE);
  // The control's x axis, the plane's normal, is the vertical.
  const Eigen::Quaterniond q(drag.orientation.w, drag.orientation.x, drag.orientation.y, drag.orientation.z);
  EXPECT_NEAR(std::abs((q * Eigen::Vector3d::UnitX()).z()), 1.0, 1e-9);
  ASSERT_EQ(drag.markers.size(), 1u);
  EXPECT_FLOAT_EQ(drag.markers[0].color.r, kHandleColour[0]);
  EXPECT_FLOAT_EQ(drag.markers[0].color.g, kHandleColour[1]);

  ASSERT_EQ(handle.menu_entries.size(), static_cast<std::size_t>(kEditorCommands));
  const char* titles[] = {"Plan", "Execute", "Add object", "Remove object", "New random instance"};
  for (int k = 0; k < kEditorCommands; ++k) {
    EXPECT_EQ(handle.menu_entries[k].id, static_cast<uint32_t>(k + 1));
    EXPECT_EQ(handle.menu_entries[k].title, titles[k]);
  }

  const auto red = objectHandle(scene, o, o.start, true, "base_link");
  EXPECT_FLOAT_EQ(red.controls[0].markers[0].color.r, kRefusedHandleColour[0]);
  EXPECT_FLOAT_EQ(red.controls[0].markers[0].color.g, kRefusedHandleColour[1]);
}

TEST(PlanMarkers, EveryActionNumberedWithBufferVisitsInTheirColour) {
  const shelf::Scene& scene = shelf::test::scene();
  const shelf::Instance instance = shelf::generateInstance(scene, 2, 1);
  int buffer = 0;
  while (buffer == instance.objects[0].goal_cell || buffer == instance.objects[1].goal_cell) ++buffer;
  shelf::Solution solution;  // object 0 to a buffer, object 1 home, object 0 from the buffer home
  shelf::Motion m;
  m.object = 0, m.from = shelf::Arrangement::kAtStart, m.to = static_cast<int16_t>(buffer);
  solution.motions.push_back(m);
  m.object = 1, m.from = shelf::Arrangement::kAtStart, m.to = static_cast<int16_t>(instance.objects[1].goal_cell);
  solution.motions.push_back(m);
  m.object = 0, m.from = static_cast<int16_t>(buffer), m.to = static_cast<int16_t>(instance.objects[0].goal_cell);
  solution.motions.push_back(m);

  const std::vector<PlannedMove> moves = plannedMoves(solution, instance, scene);
  ASSERT_EQ(moves.size(), 3u);
  EXPECT_TRUE(moves[0].to_buffer);
  EXPECT_FALSE(moves[1].to_buffer);
  EXPECT_FALSE(moves[2].to_buffer);
  EXPECT_EQ(moves[0].from, instance.objects[0].start);
  EXPECT_EQ(moves[0].to, scene.grid.center(buffer));
  EXPECT_EQ(moves[2].from, scene.grid.center(buffer));
  EXPECT_EQ(moves[0].from_name, "start");
  EXPECT_EQ(moves[0].to_name, "buffer c" + std::to_string(buffer));
  EXPECT_EQ(moves[2].from_name, "buffer c" + std::to_string(buffer));

  SceneView v;
  v.scene = &scene;
  v.instance = &instance;
  v.plan_moves = moves;
  const visualization_msgs::MarkerArray a = buildSceneMarkers(v, false);
  EXPECT_EQ(count(a, "plan_moves"), 3);
  EXPECT_EQ(count(a, "plan_labels"), 3);
  for (const auto& marker : a.markers) {
    if (marker.ns != "plan_moves" && marker.ns != "plan_labels") continue;
    const auto& rgb = marker.id == 1 ? kBufferMoveColour : kGoalMoveColour;
    EXPECT_FLOAT_EQ(marker.color.r, rgb[0]) << marker.ns << " " << marker.id;
    EXPECT_FLOAT_EQ(marker.color.b, rgb[2]) << marker.ns << " " << marker.id;
    if (marker.ns == "plan_labels") {
      const std::string number = std::to_string(marker.id) + ": #";
      EXPECT_EQ(marker.text.compare(0, number.size(), number), 0) << marker.text;
    }
  }
  v.plan_moves.clear();
  EXPECT_EQ(count(buildSceneMarkers(v, false), "plan_moves"), 0);

  shelf::PlanResult result;
  result.method = "PERTS(CIRS)";
  result.objects = 2;
  result.stats.actions = 3;
  result.stats.buffers = 1;
  result.stats.planning_seconds = 0.5;
  result.buffer_cells = {buffer, buffer};
  EXPECT_EQ(planStatusText(result, "CIRS", 12.34),
            "PERTS(CIRS): 2 objects, 3 actions, 1 buffers, 0.50 s planning\nbuffers c" + std::to_string(buffer) +
                "; executes in 12.3 s");
  result.buffer_cells.clear();
  result.stats.buffers = 0;
  EXPECT_EQ(planStatusText(result, "CIRS", 12.34),
            "PERTS(CIRS): 2 objects, 3 actions, 0 buffers, 0.50 s planning\nno buffers; executes in 12.3 s");
}
