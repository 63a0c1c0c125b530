#pragma once
#include "shelf_rearrangement/util/units.h"

namespace shelf {

class YamlReader;

// How the planner checks exactly (section collision:, and motion.check_step_deg and
// motion.max_held_tilt_deg): the clearance it keeps from shelf, objects and itself, the step
// along a motion between two checked configurations, and how far a held object may tilt from
// upright. Grasps, roadmap and motion queries all check this way; the validator has its own step
// and no clearance.
struct CollisionSettings {
  double safety_margin = 0.002;             // m
  double check_step = 0.5 * kDegToRad;      // rad, max-norm over the joints
  double max_held_tilt = 30.0 * kDegToRad;  // rad, the held object's axis from the vertical
};

// Throws InputError naming the file and key.
CollisionSettings readCollisionSettings(const YamlReader& root);

}  // namespace shelf
