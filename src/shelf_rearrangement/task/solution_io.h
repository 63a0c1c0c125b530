#pragma once
#include <string>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/scene/instance.h"

namespace shelf {

// A plan file: the moves in order, each with its segments' joint waypoints.
//   motions:
//     - {object: 0, from: -1, to: 5, segments: [{kind: transit, holding: false, waypoints: [[..], ..]}, ..]}
// `object` is the index in the instance, `from`/`to` as Arrangement::where (-1: the start).
void saveSolution(const Solution& solution, const std::string& method, const std::string& path);
// Throws InputError naming the file and key on a malformed plan.
Solution loadSolution(const std::string& path, const Instance& instance, int dof);

}  // namespace shelf
