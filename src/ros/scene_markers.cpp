#include "scene_markers.h"

#include <cmath>

#include "instance_messages.h"
#include "marker_parts.h"

namespace shelf_ros {
namespace {

visualization_msgs::Marker base(const SceneView& v, const std::string& ns, int id, int type) {
  return makeMarker(v.frame_id, ns, id, type);
}

Eigen::Isometry3d standing(const shelf::Scene& s, const Eigen::Vector2d& xy) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(xy.x(), xy.y(), s.objectCenterZ());
  return p;
}

// Per action k (from 1): an arrow above the objects from where the object stood to where it is
// put, and a label "k: #id from -> to" over its middle; buffer visits in their own colour.
void addPlanMarkers(const SceneView& v, visualization_msgs::MarkerArray& out) {
  const shelf::Scene& s = *v.scene;
  const double z = s.surface_z + s.object_height + 0.03;
  for (std::size_t k = 0; k < v.plan_moves.size(); ++k) {
    const PlannedMove& move = v.plan_moves[k];
    const auto& rgb = move.to_buffer ? kBufferMoveColour : kGoalMoveColour;
    const int number = int(k) + 1;
    auto arrow = base(v, "plan_moves", number, visualization_msgs::Marker::ARROW);
    arrow.points.push_back(point(move.from.x(), move.from.y(), z));
    arrow.points.push_back(point(move.to.x(), move.to.y(), z));
    arrow.scale.x = 0.006;  // shaft diameter
    arrow.scale.y = 0.016;  // head diameter
    arrow.scale.z = 0.025;  // head length
    setColour(arrow, rgb[0], rgb[1], rgb[2], 0.9f);
    out.markers.push_back(arrow);
    auto label = base(v, "plan_labels", number, visualization_msgs::Marker::TEXT_VIEW_FACING);
    const Eigen::Vector2d middle = 0.5 * (move.from + move.to);
    label.pose.position = point(middle.x(), middle.y(), z + 0.03 + 0.02 * (k % 3));  // near labels apart
    label.scale.z = 0.035;
    setColour(label, rgb[0], rgb[1], rgb[2], 1.0f);
    label.text =
        std::to_string(number) + ": #" + std::to_string(move.object_id) + " " + move.from_name + " -> " + move.to_name;
    out.markers.push_back(label);
  }
}

// Shelf boxes, translucent grey; the pedestal a little darker.
void addShelfMarkers(const SceneView& v, visualization_msgs::MarkerArray& out) {
  const shelf::Scene& s = *v.scene;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const shelf::Box& b = s.obstacles[i];
    auto m = base(v, "shelf", int(i), visualization_msgs::Marker::CUBE);
    m.pose.position = point(b.center.x(), b.center.y(), b.center.z());
    m.scale.x = b.size.x();
    m.scale.y = b.size.y();
    m.scale.z = b.size.z();
    const bool pedestal = b.name == "pedestal";
    setColour(m, pedestal ? 0.35f : 0.75f, pedestal ? 0.35f : 0.65f, pedestal ? 0.38f : 0.5f, pedestal ? 0.9f : 0.3f);
    out.markers.push_back(m);
  }
}

// The candidate grid, faint: one marker for all cells, on the shelf surface.
void addGridMarker(const SceneView& v, visualization_msgs::MarkerArray& out) {
  const shelf::Scene& s = *v.scene;
  auto m = base(v, "grid", 0, visualization_msgs::Marker::SPHERE_LIST);
  m.scale.x = m.scale.y = m.scale.z = 0.012;
  setColour(m, 0.2f, 0.2f, 0.2f, 0.35f);
  for (int c = 0; c < s.grid.size(); ++c)
    m.points.push_back(point(s.grid.center(c).x(), s.grid.center(c).y(), s.surface_z + 0.003));
  out.markers.push_back(m);
}

// Buffer cells the plan uses: flat orange discs.
void addBufferMarkers(const SceneView& v, visualization_msgs::MarkerArray& out) {
  const shelf::Scene& s = *v.scene;
  for (int cell : v.buffer_cells) {
    if (cell < 0 || cell >= s.grid.size()) continue;
    auto m = base(v, "buffers", cell, visualization_msgs::Marker::CYLINDER);
    m.pose.position = point(s.grid.center(cell).x(), s.grid.center(cell).y(), s.surface_z + 0.004);
    m.scale.x = m.scale.y = 2.0 * s.object_radius + 0.006;
    m.scale.z = 0.006;
    setColour(m, 1.0f, 0.55f, 0.0f, 0.8f);
    out.markers.push_back(m);
  }
}

// Per object, in its goal column's colour: a faint ghost at its goal and the object where it is
// now (the carried one where the gripper holds it).
void addObjectMarkers(const SceneView& v, const shelf::Instance& instance, visualization_msgs::MarkerArray& out) {
  const shelf::Scene& s = *v.scene;
  for (std::size_t k = 0; k < instance.objects.size(); ++k) {
    const shelf::ObjectSpec& o = instance.objects[k];
    const int col = o.goal_cell >= 0 ? s.grid.colOf(o.goal_cell) : 0;
    const auto rgb = columnColour(col, s.grid.cols());
    auto g = base(v, "goals", o.id, visualization_msgs::Marker::CYLINDER);
    g.pose = poseMessage(standing(s, o.goal));
    g.scale.x = g.scale.y = 2.0 * s.object_radius;
    g.scale.z = s.object_height;
    setColour(g, rgb[0], rgb[1], rgb[2], 0.25f);
    out.markers.push_back(g);
    auto m = base(v, "objects", o.id, visualization_msgs::Marker::CYLINDER);
    if (int(k) == v.objects.held) {
      m.pose = poseMessage(v.objects.held_pose);
    } else {
      const Eigen::Vector2d xy = k < v.objects.positions.size() ? v.objects.positions[k] : o.start;
      m.pose = poseMessage(standing(s, xy));
    }
    m.scale.x = m.scale.y = 2.0 * s.object_radius;
    m.scale.z = s.object_height;
    setColour(m, rgb[0], rgb[1], rgb[2], 1.0f);
    out.markers.push_back(m);
  }
}

// Status text above the shelf.
void addStatusMarker(const SceneView& v, visualization_msgs::MarkerArray& out) {
  const shelf::Scene& s = *v.scene;
  auto m = base(v, "status", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
  m.pose.position = point(0.5 * (s.interior_min.x() + s.interior_max.x()), 0.0, s.interior_max.z() + 0.15);
  m.scale.z = 0.06;
  setColour(m, 1.0f, 1.0f, 1.0f, 1.0f);
  m.text = v.status;
  out.markers.push_back(m);
}

}  // namespace

std::array<float, 3> columnColour(int col, int cols) {
  // Hue from red (column 0) through green to blue/violet (last column), full saturation.
  const double h = cols > 1 ? 0.8 * col / double(cols - 1) : 0.0;  // 0..0.8 of the wheel
  const double x = h * 6.0;
  const int i = static_cast<int>(std::floor(x)) % 6;
  const double f = x - std::floor(x);
  const double q = 1.0 - f;
  double r = 0, g = 0, b = 0;
  switch (i) {
    case 0:
      r = 1;
      g = f;
      b = 0;
      break;
    case 1:
      r = q;
      g = 1;
      b = 0;
      break;
    case 2:
      r = 0;
      g = 1;
      b = f;
      break;
    case 3:
      r = 0;
      g = q;
      b = 1;
      break;
    case 4:
      r = f;
      g = 0;
      b = 1;
      break;
    default:
      r = 1;
      g = 0;
      b = q;
      break;
  }
  return {float(r), float(g), float(b)};
}

visualization_msgs::MarkerArray buildSceneMarkers(const SceneView& v, bool delete_all) {
  visualization_msgs::MarkerArray out;
  if (delete_all) {
    visualization_msgs::Marker d = base(v, "", 0, visualization_msgs::Marker::CUBE);
    d.action = visualization_msgs::Marker::DELETEALL;
    out.markers.push_back(d);
  }
  addShelfMarkers(v, out);
  addGridMarker(v, out);
  addBufferMarkers(v, out);
  if (v.instance) addObjectMarkers(v, *v.instance, out);
  addPlanMarkers(v, out);
  addStatusMarker(v, out);
  return out;
}

}  // namespace shelf_ros
