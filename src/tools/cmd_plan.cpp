// `rearrange plan`, `rearrange validate` and `rearrange demo`.
#include <iomanip>
#include <iostream>

#include "cli.h"
#include "shelf_rearrangement/task/planning.h"
#include "shelf_rearrangement/task/solution_io.h"
#include "shelf_rearrangement/validation/solution_validator.h"

namespace shelf::cli {
namespace {

Instance instanceFrom(const Args& args, const Scene& scene) {
  if (args.has("instance")) {
    if (args.has("objects")) throw UsageError("give --instance or --objects, not both");
    return loadInstance(args.text("instance"), scene);
  }
  if (!args.has("objects")) throw UsageError("--instance FILE or --objects N [--seed K] is required");
  return generateInstance(scene, args.integer("objects", 0), args.integer("seed", 1));
}

void printSummary(const PlanResult& r, const Instance& inst) {
  std::cout << std::fixed << std::setprecision(3) << r.method << " on " << inst.source << " (" << r.objects
            << " objects): " << (r.solved() ? "solved" : "NOT solved") << " - " << r.message << "\n";
  if (!r.solved()) return;
  const PlanStatistics& s = r.stats;
  std::cout << "  actions " << s.actions << ", buffers " << s.buffers;
  if (s.buffers_dropped > 0) std::cout << " (" << s.buffers_dropped << " fewer than in the first plan found)";
  if (s.proven_buffer_bound >= 0)
    std::cout << " (at least " << s.proven_buffer_bound << " needed"
              << (s.buffers <= s.proven_buffer_bound ? ": optimal)" : ")");
  std::cout << ", planning " << s.planning_seconds << " s, execution " << s.execution_seconds << " s, motion queries "
            << s.motion.motion_queries << " (" << static_cast<double>(s.motion.motion_queries) / s.actions
            << " per action)\n  order:";
  for (std::size_t i = 0; i < r.solution.motions.size(); ++i) {
    const Motion& m = r.solution.motions[i];
    std::cout << " " << r.order[i] << (m.to != inst.objects[m.object].goal_cell ? "(buffer)" : "");
  }
  std::cout << "\n  validated by the independent checker: " << (r.solved() ? "yes" : "no") << "\n";
}

const char* kPlanUsage =
    "rearrange plan (--instance FILE | --objects N [--seed K]) [--method CIRS|DFSDP|mRS] [--local-only]\n"
    "               [--non-labeled] [--time-limit S] [--planner-seed K] [--scene FILE] [--cache FILE]\n"
    "               [--nodes N] [--json] [--out PLAN.yaml]\n"
    "  Plans the rearrangement with PERTS over the chosen monotone solver (default CIRS), or the\n"
    "  monotone solver alone with --local-only. Every plan reported solved passed the validator.\n"
    "  --nodes overrides the scene's roadmap.nodes (a smaller roadmap builds in seconds).\n"
    "  Exit 0 when solved, 3 when not.";

int plan(int argc, char** argv) {
  const Args args(
      argc, argv,
      {"instance", "objects", "seed", "method", "time-limit", "planner-seed", "scene", "cache", "nodes", "out"},
      {"local-only", "non-labeled", "json"});
  const Context ctx = loadContext(args);
  const Instance inst = instanceFrom(args, ctx.config.scene);
  PlanRequest req;
  req.method = args.text("method", ctx.config.planner.method);
  req.local_only = args.flag("local-only");
  req.labeled = !args.flag("non-labeled");
  req.time_limit = args.number("time-limit", ctx.config.planner.time_limit);
  req.seed = static_cast<unsigned>(args.integer("planner-seed", ctx.config.planner.seed));
  if (req.time_limit <= 0) throw UsageError("--time-limit must be positive");
  RearrangementPlanner planner(ctx.config, ctx.robot, Progress::stderrSink(), args.text("cache", ""));
  const PlanResult r = planner.plan(inst, req);
  if (r.solved() && args.has("out")) saveSolution(r.solution, r.method, args.text("out"));
  if (args.flag("json")) {
    Json j;
    forEachPlanField(r, req, planner.roadmapInfo(), [&j](const char* key, const auto& value) { j.add(key, value); });
    std::cout << j.str() << "\n";
  } else {
    printSummary(r, inst);
    if (r.solved() && args.has("out")) std::cout << "  plan written to " << args.text("out") << "\n";
  }
  return r.solved() ? 0 : 3;
}

const char* kValidateUsage =
    "rearrange validate --instance FILE --plan PLAN.yaml [--scene FILE] [--json]\n"
    "  Replays a saved plan against the independent exact collision check, joint limits,\n"
    "  continuity and the goal arrangement. Exit 0 when valid, 3 when not.";

int validate(int argc, char** argv) {
  const Args args(argc, argv, {"instance", "plan", "scene"}, {"json"});
  if (!args.has("instance") || !args.has("plan")) throw UsageError("--instance and --plan are required");
  const Context ctx = loadContext(args);
  const Instance inst = loadInstance(args.text("instance"), ctx.config.scene);
  const Solution s = loadSolution(args.text("plan"), inst, ctx.robot->dof());
  const ValidationReport v =
      validateSolution(ctx.config.scene, ctx.config.grasp, ctx.config.validator, ctx.robot, inst, s);
  if (args.flag("json"))
    std::cout << Json()
                     .add("valid", v.valid)
                     .add("message", v.message)
                     .add("motion", v.motion)
                     .add("segment", v.segment)
                     .add("waypoint", v.waypoint)
                     .add("actions", static_cast<int>(s.motions.size()))
                     .str()
              << "\n";
  else
    std::cout << args.text("plan") << ": " << (v.valid ? "valid" : "INVALID: " + v.message) << "\n";
  return v.valid ? 0 : 3;
}

const char* kDemoUsage =
    "rearrange demo [--objects N] [--seed K] [--time-limit S] [--scene FILE]\n"
    "  Plans the default non-monotone 10-object instance with PERTS(CIRS) and prints the summary.";

int demo(int argc, char** argv) {
  const Args args(argc, argv, {"objects", "seed", "time-limit", "scene"}, {});
  const Context ctx = loadContext(args);
  const Instance inst = generateInstance(ctx.config.scene, args.integer("objects", 10), args.integer("seed", 4));
  RearrangementPlanner planner(ctx.config, ctx.robot, Progress::stderrSink());
  PlanRequest req;
  req.time_limit = args.number("time-limit", 120);
  const PlanResult r = planner.plan(inst, req);
  printSummary(r, inst);
  return r.solved() ? 0 : 3;
}

const Register kPlan({"plan", "plan a rearrangement (PERTS over CIRS by default)", kPlanUsage, plan});
const Register kValidate({"validate", "check a saved plan with the independent validator", kValidateUsage, validate});
const Register kDemo({"demo", "plan the default 10-object instance and print the plan", kDemoUsage, demo});

}  // namespace
}  // namespace shelf::cli
