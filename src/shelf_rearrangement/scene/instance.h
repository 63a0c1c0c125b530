#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "shelf_rearrangement/scene/scene.h"

namespace shelf {

struct ObjectSpec {
  int id = 0;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  int goal_cell = -1;
};

// One rearrangement problem: objects (indexed 0..n-1 internally, in file order) with their
// start positions anywhere in the shelf and goals on grid cells.
struct Instance {
  std::string source;  // file it came from, or "generated(N, seed)"
  std::vector<ObjectSpec> objects;
  int size() const { return static_cast<int>(objects.size()); }
};

// Reads `objects: [{id, start: [x, y], goal: [x, y]}, ...]` and validates it against the scene
// (inside the shelf, no overlaps, goals on cells within 1 mm, unique ids). Throws InputError.
Instance loadInstance(const std::string& path, const Scene& scene);
// The same checks on an instance in memory; `source` names it in the error.
void validateInstance(const Instance& instance, const Scene& scene);
void saveInstance(const Instance& instance, const std::string& path);

// Draws starts by the scene's sampling rule from (object count, seed); goals follow the
// scene's goal layout. Deterministic for a given (scene, count, seed).
Instance generateInstance(const Scene& scene, int object_count, unsigned seed);

}  // namespace shelf
