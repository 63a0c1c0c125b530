#pragma once
// The small pieces every marker of the node is built from, shared by the scene, plan and
// editor markers.
#include <visualization_msgs/Marker.h>

#include <Eigen/Geometry>
#include <string>

namespace shelf_ros {

inline visualization_msgs::Marker makeMarker(const std::string& frame_id, const std::string& ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame_id;
  m.header.stamp = ros::Time(0);
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.frame_locked = false;
  return m;
}

inline void setColour(visualization_msgs::Marker& m, float r, float g, float b, float a) {
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
}

inline geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

}  // namespace shelf_ros
