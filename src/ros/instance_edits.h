#pragma once
// The edits the RViz editor makes to an instance. Each one checks the edited copy with the
// library's instance checks (inside the shelf, no overlap, goals on cells, unique ids): when it
// passes, `instance` becomes it and the call returns true; otherwise `instance` is left as it
// was and `why` says what the checks found. No ROS here: the unit tests call these directly.
#include <Eigen/Core>
#include <string>

#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf_ros {

// Puts the start of object `index` (instance order) at `xy` on the shelf floor.
bool moveObject(const shelf::Scene& scene, int index, const Eigen::Vector2d& xy, shelf::Instance& instance,
                std::string& why);

// Adds one object: the lowest id whose goal cell (the scene's goal layout) no object has, its
// start the first grid cell, in cell order, where it passes the checks.
bool addObject(const shelf::Scene& scene, shelf::Instance& instance, std::string& why);

// Removes object `index`; the last object stays (a plan needs one).
bool removeObject(const shelf::Scene& scene, int index, shelf::Instance& instance, std::string& why);

}  // namespace shelf_ros
