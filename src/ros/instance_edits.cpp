#include "instance_edits.h"

#include <exception>
#include <utility>

namespace shelf_ros {
namespace {

const char kEditedSuffix[] = " (edited)";

// `edited` replaces `instance` when the library's checks pass it.
bool accept(const shelf::Scene& scene, shelf::Instance edited, shelf::Instance& instance, std::string& why) {
  const std::string& source = edited.source;
  if (source.size() < sizeof kEditedSuffix - 1 ||
      source.compare(source.size() - (sizeof kEditedSuffix - 1), std::string::npos, kEditedSuffix) != 0)
    edited.source += kEditedSuffix;
  try {
    shelf::validateInstance(edited, scene);
  } catch (const std::exception& e) {  // InputError: names the object and what is wrong
    why = e.what();
    return false;
  }
  instance = std::move(edited);
  return true;
}

bool validIndex(const shelf::Instance& instance, int index, std::string& why) {
  if (index >= 0 && index < instance.size()) return true;
  why = "no object " + std::to_string(index) + " in an instance of " + std::to_string(instance.size());
  return false;
}

// The lowest id not in use whose goal cell is free, or -1.
int freeGoalId(const shelf::Scene& scene, const shelf::Instance& instance) {
  for (int id = 0; id < static_cast<int>(scene.goal_cells.size()); ++id) {
    bool taken = false;
    for (const shelf::ObjectSpec& o : instance.objects)
      taken = taken || o.id == id || o.goal_cell == scene.goal_cells[id];
    if (!taken) return id;
  }
  return -1;
}

}  // namespace

bool moveObject(const shelf::Scene& scene, int index, const Eigen::Vector2d& xy, shelf::Instance& instance,
                std::string& why) {
  if (!validIndex(instance, index, why)) return false;
  shelf::Instance edited = instance;
  edited.objects[index].start = xy;
  return accept(scene, std::move(edited), instance, why);
}

bool addObject(const shelf::Scene& scene, shelf::Instance& instance, std::string& why) {
  const int id = freeGoalId(scene, instance);
  if (id < 0) {
    why = "every goal of the scene has an object";
    return false;
  }
  shelf::ObjectSpec spec;
  spec.id = id;
  spec.goal_cell = scene.goal_cells[id];
  spec.goal = scene.grid.center(spec.goal_cell);
  for (int cell = 0; cell < scene.grid.size(); ++cell) {
    shelf::Instance edited = instance;
    spec.start = scene.grid.center(cell);
    edited.objects.push_back(spec);
    std::string not_here;
    if (accept(scene, std::move(edited), instance, not_here)) return true;
  }
  why = "no free place on the shelf for object id " + std::to_string(id);
  return false;
}

bool removeObject(const shelf::Scene& scene, int index, shelf::Instance& instance, std::string& why) {
  if (!validIndex(instance, index, why)) return false;
  if (instance.size() == 1) {
    why = "the last object stays: a plan needs one";
    return false;
  }
  shelf::Instance edited = instance;
  edited.objects.erase(edited.objects.begin() + index);
  return accept(scene, std::move(edited), instance, why);
}

}  // namespace shelf_ros
