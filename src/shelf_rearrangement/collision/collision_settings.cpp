#include "shelf_rearrangement/collision/collision_settings.h"

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

CollisionSettings readCollisionSettings(const YamlReader& root) {
  CollisionSettings s;
  const YamlReader m = root.child("motion");
  s.check_step = m.number("check_step_deg") * kDegToRad;
  m.requirePositive("check_step_deg", s.check_step);
  s.max_held_tilt = m.number("max_held_tilt_deg") * kDegToRad;
  if (!(s.max_held_tilt >= 0.0 && s.max_held_tilt < 90.0 * kDegToRad))
    m.fail("max_held_tilt_deg", "must lie in [0, 90)");
  const YamlReader c = root.child("collision");
  s.safety_margin = c.number("safety_margin");
  if (s.safety_margin < 0.0) c.fail("safety_margin", "must not be negative");
  return s;
}

}  // namespace shelf
