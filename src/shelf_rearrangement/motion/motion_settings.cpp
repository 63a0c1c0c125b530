#include "shelf_rearrangement/motion/motion_settings.h"

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

MotionSettings readMotionSettings(const YamlReader& root) {
  const YamlReader m = root.child("motion");
  MotionSettings s;
  s.shortcut_iterations = m.integer("shortcut_iterations");
  s.velocity_scale = m.number("velocity_scale");
  s.sampling_samples = m.integer("sampling_samples");
  s.sampling_queries_per_move = m.integer("sampling_queries_per_move");
  if (s.sampling_samples < 0) m.fail("sampling_samples", "must be 0 (off) or positive");
  if (s.sampling_queries_per_move < 0) m.fail("sampling_queries_per_move", "must be 0 (off) or positive");
  if (!(s.velocity_scale > 0.0 && s.velocity_scale <= 1.0)) m.fail("velocity_scale", "must lie in (0, 1]");
  s.trajectory_rate = m.number("trajectory_rate");
  m.requirePositive("trajectory_rate", s.trajectory_rate);
  return s;
}

}  // namespace shelf
