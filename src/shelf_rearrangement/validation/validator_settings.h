#pragma once
#include "shelf_rearrangement/util/units.h"

namespace shelf {

class YamlReader;

// The independent validator (section validator:): every straight piece of a plan is replayed at
// this step, apart from the planner's own check step.
struct ValidatorSettings {
  double step = 0.5 * kDegToRad;  // rad, max-norm over the joints
};

// Throws InputError naming the file and key.
ValidatorSettings readValidatorSettings(const YamlReader& root);

}  // namespace shelf
