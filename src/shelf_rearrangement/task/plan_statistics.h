#pragma once
#include "shelf_rearrangement/motion/motion_types.h"

namespace shelf {

// The figures of one plan request, filled where each arises (PERTS or the monotone solver, the
// motion layer, the planner) and carried by value to every report: the JSON line of
// `rearrange plan`, the experiment's results.csv and summary, the ROS response.
struct PlanStatistics {
  int actions = 0;                 // moves of the plan found (0: none)
  int buffers = 0;                 // of those, the moves beyond one per object to move
  int buffers_dropped = 0;         // buffer visits PERTS removed from the best plan it found
  int buffer_lower_bound = -1;     // BufferBound::remaining(start), at least 1 when a complete
                                   // monotone search found no plan on the roadmap's paths (the
                                   // thorough moves of the grasp model may beat that; -1: not computed)
  int first_plan_buffers = -1;     // buffers of PERTS's first plan (-1: none)
  int model_plan_buffers = -1;     // buffers of the plan the grasp model's candidates gave (-1: none)
  long model_conflicts = 0;        // failed moves the grasp model learnt from
  int model_buffer_bound = -1;     // the grasp model had no plan with fewer buffers, the moves learnt
                                   // to fail left out (-1: not searched)
  long moves_tried = 0;            // every move planned: local solvers, perturbations, grasp model, dropBuffers
  long pruned_moves = 0;           // moves CIRS skipped by its invalidity constraints
  double planning_seconds = 0.0;   // from the request to the smoothed plan, validation excluded
  double execution_seconds = 0.0;  // duration of the solved plan's timed trajectory
  MotionStats motion;              // the motion layer's counters

  double motionQueriesPerAction() const { return actions ? static_cast<double>(motion.motion_queries) / actions : 0.0; }

  // Every reported figure as f(key, column, value): its key in the JSON line, its column in
  // results.csv (nullptr: not a column), in the order both write them. A new figure is one line.
  template <class F>
  void forEachField(F&& f) const {
    //  JSON key                     results.csv column     value
    f("planning_seconds", "seconds", planning_seconds);
    f("execution_seconds", "execution_seconds", execution_seconds);
    f("actions", "actions", actions);
    f("buffers", "buffers", buffers);
    f("buffers_dropped", "buffers_dropped", buffers_dropped);
    f("buffer_lower_bound", "buffer_lower_bound", buffer_lower_bound);
    f("first_plan_buffers", nullptr, first_plan_buffers);
    f("model_plan_buffers", nullptr, model_plan_buffers);
    f("model_conflicts", nullptr, model_conflicts);
    f("model_buffer_bound", "model_buffer_bound", model_buffer_bound);
    f("motion_queries", "motion_queries", motion.motion_queries);
    f("motion_queries_per_action", nullptr, motionQueriesPerAction());
    f("collision_checks", nullptr, motion.collision_checks);
    f("moves_tried", "moves_tried", moves_tried);
    f("pruned_moves", nullptr, pruned_moves);
    f("sampling_queries", "sampling_queries", motion.sampling_queries);
    f("sampling_solved", "sampling_solved", motion.sampling_solved);
  }
};

}  // namespace shelf
