#pragma once
#include "shelf_rearrangement/motion/motion_types.h"

namespace shelf {

// The figures of one plan request, filled where each arises (PERTS or the monotone solver, the
// motion layer, the planner) and carried by value to every report: the JSON line of
// `rearrange plan`, the experiment's results.csv and summary, the ROS response.
struct PlanStatistics {
  int actions = 0;                   // moves of the plan found (0: none)
  int buffers = 0;                   // of those, the moves beyond one per object to move
  int buffers_dropped = 0;           // buffer visits PERTS removed from the best plan it found
  int relaxation_buffer_bound = -1;  // BufferBound::remaining(start): the grasp relaxation's count,
                                     // a bound for any motion layer (-1: not computed)
  int relaxation_bound_exact = -1;   // 1: that count is the relaxation's optimum; 0: a lower bound on it
                                     // (a group of objects blocking one another was split); -1: not computed
  int buffer_lower_bound = -1;       // the relaxation's count, at least 1 when a complete monotone
                                     // search found no plan on the roadmap's paths: a bound for the
                                     // roadmap's moves only (the grasp model's thorough moves may beat it)
  int first_plan_buffers = -1;       // buffers of PERTS's first plan (-1: none)
  int model_plan_buffers = -1;       // buffers of the plan the grasp model's candidates gave (-1: none)
  long model_conflicts = 0;          // failed moves the grasp model learnt from
  int model_buffer_bound = -1;       // the grasp model had no plan with fewer buffers, the moves learnt
                                     // to fail left out (-1: not searched)
  int proven_buffer_bound = -1;      // no plan of PERTS's moves with fewer buffers exists: the relaxation's
                                     // count, raised by the grasp model's proof (Perts::provenBufferBound;
                                     // -1: not computed). Equal to `buffers`, the plan is optimal.
  double proof_seconds = 0.0;        // spent raising proven_buffer_bound beyond the relaxation's count
  long moves_tried = 0;              // every move planned: local solvers, perturbations, grasp model, dropBuffers
  long pruned_moves = 0;             // moves CIRS skipped by its invalidity constraints
  double planning_seconds = 0.0;     // from the request to the smoothed plan, validation excluded
  double validation_seconds = 0.0;   // the validator's replay of the plan found (0: none found)
  double execution_seconds = 0.0;    // duration of the solved plan's timed trajectory
  // The held object in the validated plan (ValidationReport; -1: no plan validated): its
  // largest tilt from upright, its lowest point's smallest height above the surface while carried.
  double max_held_tilt_deg = -1.0;
  double min_held_clearance_mm = -1.0;
  MotionStats motion;  // the motion layer's counters

  double motionQueriesPerAction() const { return actions ? static_cast<double>(motion.motion_queries) / actions : 0.0; }

  // Every reported figure as f(key, column, value): its key in the JSON line, its column in
  // results.csv (nullptr: not a column), in the order both write them; the non-const form lets a
  // reader fill them. A new figure is one line.
  template <class F>
  void forEachField(F&& f) const {
    visitFields(*this, f);
  }
  template <class F>
  void forEachField(F&& f) {
    visitFields(*this, f);
  }

 private:
  template <class Self, class F>
  static void visitFields(Self& s, F& f) {
    //  JSON key                     results.csv column     value
    f("planning_seconds", "seconds", s.planning_seconds);
    f("validation_seconds", nullptr, s.validation_seconds);
    f("execution_seconds", "execution_seconds", s.execution_seconds);
    f("max_held_tilt_deg", "max_held_tilt_deg", s.max_held_tilt_deg);
    f("min_held_clearance_mm", "min_held_clearance_mm", s.min_held_clearance_mm);
    f("actions", "actions", s.actions);
    f("buffers", "buffers", s.buffers);
    f("buffers_dropped", "buffers_dropped", s.buffers_dropped);
    f("relaxation_buffer_bound", "relaxation_buffer_bound", s.relaxation_buffer_bound);
    f("relaxation_bound_exact", "relaxation_bound_exact", s.relaxation_bound_exact);
    f("buffer_lower_bound", "buffer_lower_bound", s.buffer_lower_bound);
    f("first_plan_buffers", nullptr, s.first_plan_buffers);
    f("model_plan_buffers", nullptr, s.model_plan_buffers);
    f("model_conflicts", nullptr, s.model_conflicts);
    f("model_buffer_bound", "model_buffer_bound", s.model_buffer_bound);
    f("proven_buffer_bound", "proven_buffer_bound", s.proven_buffer_bound);
    f("proof_seconds", "proof_seconds", s.proof_seconds);
    f("motion_queries", "motion_queries", s.motion.motion_queries);
    f("motion_queries_per_action", nullptr, s.motionQueriesPerAction());
    f("collision_checks", nullptr, s.motion.collision_checks);
    f("moves_tried", "moves_tried", s.moves_tried);
    f("pruned_moves", nullptr, s.pruned_moves);
    f("sampling_queries", "sampling_queries", s.motion.sampling_queries);
    f("sampling_solved", "sampling_solved", s.motion.sampling_solved);
  }
};

}  // namespace shelf
