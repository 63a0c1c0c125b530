#pragma once
#include "shelf_rearrangement/util/units.h"

namespace shelf {

class YamlReader;

// How the planner checks exactly (section collision:, and motion.check_step_deg): the clearance
// it keeps from shelf, objects and itself, and the step along a motion between two checked
// configurations. Grasps, roadmap and motion queries all check this way; the validator has its
// own step and no clearance.
struct CollisionSettings {
  double safety_margin = 0.002;         // m
  double check_step = 0.5 * kDegToRad;  // rad, max-norm over the joints
};

// Throws InputError naming the file and key.
CollisionSettings readCollisionSettings(const YamlReader& root);

}  // namespace shelf
