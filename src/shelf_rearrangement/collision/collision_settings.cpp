#include "shelf_rearrangement/collision/collision_settings.h"

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

CollisionSettings readCollisionSettings(const YamlReader& root) {
  CollisionSettings s;
  const YamlReader m = root.child("motion");
  s.check_step = m.number("check_step_deg") * kDegToRad;
  m.requirePositive("check_step_deg", s.check_step);
  const YamlReader c = root.child("collision");
  s.safety_margin = c.number("safety_margin");
  if (s.safety_margin < 0.0) c.fail("safety_margin", "must not be negative");
  return s;
}

}  // namespace shelf
