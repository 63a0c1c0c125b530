#pragma once
#include "shelf_rearrangement/util/units.h"

namespace shelf {

class YamlReader;

// The independent validator (section validator:): every straight piece of a plan is replayed at
// this step, apart from the planner's own check step; a held object may tilt from upright by at
// most max_held_tilt (motion.max_held_tilt_deg, the bound the planner keeps). The motions are
// replayed on `threads` threads (0: one per core), each with a collision world of its own.
struct ValidatorSettings {
  double step = 0.5 * kDegToRad;            // rad, max-norm over the joints
  double max_held_tilt = 30.0 * kDegToRad;  // rad
  int threads = 0;
};

// Throws InputError naming the file and key.
ValidatorSettings readValidatorSettings(const YamlReader& root);

}  // namespace shelf
