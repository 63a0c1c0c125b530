#pragma once
#include <cmath>

namespace shelf {

// The config file gives angles in degrees (its keys ending in _deg); the code works in radians.
constexpr double kDegToRad = M_PI / 180.0;

}  // namespace shelf
