#include "shelf_rearrangement/validation/validator_settings.h"

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

ValidatorSettings readValidatorSettings(const YamlReader& root) {
  const YamlReader v = root.child("validator");
  ValidatorSettings s;
  s.step = v.number("step_deg") * kDegToRad;
  v.requirePositive("step_deg", s.step);
  s.threads = v.integerOr("threads", 0);
  if (s.threads < 0) v.fail("threads", "expected 0 (one per core) or a positive count");
  return s;
}

}  // namespace shelf
