#include "shelf_rearrangement/task/planner_settings.h"

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

PlannerSettings readPlannerSettings(const YamlReader& root) {
  const YamlReader p = root.child("planner");
  PlannerSettings s;
  s.method = p.text("method");
  s.time_limit = p.number("time_limit");
  p.requirePositive("time_limit", s.time_limit);
  s.perts_max_perturbations = p.integer("perts_max_perturbations");
  if (s.perts_max_perturbations < 0) p.fail("perts_max_perturbations", "must be 0 (no cap) or positive");
  s.perts_improve_effort = p.number("perts_improve_effort");
  if (!(s.perts_improve_effort >= 0.0)) p.fail("perts_improve_effort", "must be 0 or positive");
  s.perts_model_move_budget = p.integer("perts_model_move_budget");
  if (s.perts_model_move_budget < 0) p.fail("perts_model_move_budget", "must be 0 or positive");
  s.perts_prove_checks = p.integer("perts_prove_checks");
  if (s.perts_prove_checks < 0) p.fail("perts_prove_checks", "must be 0 (no proof) or positive");
  s.seed = static_cast<unsigned>(p.integer("seed"));
  return s;
}

}  // namespace shelf
