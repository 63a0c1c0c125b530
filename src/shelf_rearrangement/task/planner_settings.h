#pragma once
#include <string>

namespace shelf {

class YamlReader;

// The rearrangement planner (section planner:): the local solver, the defaults of a plan request
// and PERTS (task/perts.h). perts_attempts_per_node, perts_level_decay and perts_drop_buffers are
// not in the config file.
struct PlannerSettings {
  std::string method = "CIRS";  // monotone solver: CIRS, DFSDP or mRS
  double time_limit = 180.0;    // s, a request's default
  unsigned seed = 1;            // a request's default
  // Successful perturbations allowed (0: unlimited, the deadline alone ends the search).
  int perts_max_perturbations = 0;
  // Once a plan is found, the search may go on, among the nodes from which a plan with fewer
  // buffers can come, until it has planned (1 + perts_improve_effort) times the moves it planned to
  // find the first (0: return the first plan).
  double perts_improve_effort = 3.0;
  // When the first subtree holds no plan, candidate plans are drawn from GraspModelSearch and
  // planned (see Perts::planWithModel) before any perturbation, for up to this many moves
  // planned (0: not at all). Perturbations take over when none succeeds.
  long perts_model_move_budget = 3000;
  // Node selection promotes few buffers. Nodes are grouped by a key: until the first plan, the
  // paper's perturbation level; after it, the fewest buffers a plan through a perturbation of the
  // node can have, its level plus max(1, BufferBound::remaining). The lowest key whose
  // perturbation attempts are below attempts_per_node x (its node count) is chosen; when every
  // key has used its allowance, a key is drawn with weight level_decay^(key - lowest). A node is
  // then drawn uniformly among those with the key. (Ordered by the bound from the start, the
  // search found plans with fewer buffers but ran out of time on more instances: measured.)
  int perts_attempts_per_node = 8;
  double perts_level_decay = 0.25;
  // Then the buffer visits the best plan can do without are dropped (see Perts::dropBuffers).
  bool perts_drop_buffers = true;
  // When the plan has more buffers than the relaxation's bound, a search of the grasp model for
  // a plan with fewer may raise the bound up to the plan's count, proving it optimal (see
  // Perts::provenBufferBound), with at most this many checks (0: not searched).
  long perts_prove_checks = 0;
};

// Throws InputError naming the file and key.
PlannerSettings readPlannerSettings(const YamlReader& root);

}  // namespace shelf
