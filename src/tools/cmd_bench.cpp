// `rearrange bench`: micro-benchmarks of the motion layer, and the paper's experiments.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>

#include "cli.h"
#include "shelf_rearrangement/bench/experiment.h"
#include "shelf_rearrangement/bench/micro.h"

namespace shelf::cli {
namespace {

const char* kUsage =
    "rearrange bench --micro [--samples N] [--json]\n"
    "rearrange bench --experiment ablation|monotone|nonmonotone [--objects 6-12] [--instances N]\n"
    "                [--time-limit S] [--methods CIRS,DFSDP,mRS] [--jobs J] [--out DIR]\n"
    "                [--classify-time-limit S] [--max-seeds K] [--json]\n"
    "rearrange bench --experiment soak [--instances N] [--time-limit S] [--jobs J] [--seed K]\n"
    "                [--objects 6-12] [--methods CIRS] [--out DIR] [--json]\n"
    "  --micro: medians of labeled and non-labeled A* queries (and of the labeled search alone,\n"
    "  without the exact check of the path), one collision check, one IK solve and one\n"
    "  pick-and-place on random queries in 12-object arrangements (A*: between pre-grasps clear\n"
    "  of the objects).\n"
    "  --experiment: the paper's protocol; writes DIR/results.csv, DIR/summary.md and PNG plots\n"
    "  (success and time per object count, with Debian's python3-matplotlib). Seeds 1..K (default\n"
    "  400) per object count are classified until N instances of the wanted kind are found.\n"
    "  --experiment soak: N distinct instances, unclassified, each planned with PERTS and checked\n"
    "  by the validator. std::mt19937 seeded with K (default 1) draws for each its object count,\n"
    "  uniform over --objects, and its instance seed, uniform in 100000..999999 (no test and no\n"
    "  protocol experiment uses these). Default time limit: the scene's planner.time_limit.\n"
    "  Writes DIR/results.csv (one row per run) and DIR/summary.md: solved, invalid (plans the\n"
    "  validator rejected), crashes (exceptions escaping a run, with their messages), unsolved,\n"
    "  worst and 99th-percentile overrun of the limit, peak resident memory. Exit status 3 when a\n"
    "  plan was invalid or a run crashed.\n"
    "  Common: [--scene FILE] [--cache FILE].";

// The plot script is installed beside this executable (catkin_install_python; the devel space
// holds a relay to the source file there too).
std::string plotScript() {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string path(exe, std::size_t(n));
    path = path.substr(0, path.find_last_of('/')) + "/plot_results.py";
    if (access(path.c_str(), R_OK) == 0) return path;
  }
  return packageDirectory() + "/src/tools/plot_results.py";
}

// The --micro benchmarks, printed or as one JSON line.
int runMicro(const Args& args, const Context& ctx, const LabeledRoadmap& roadmap) {
  const auto m =
      runMicroBenchmarks(ctx.config, ctx.robot, roadmap, args.integer("samples", 200), args.integer("seed", 1));
  Json j;
  for (const auto& [k, v] : m) j.add(k, v);
  j.add("roadmap_nodes", roadmap.nodeCount()).add("roadmap_edges", roadmap.edgeCount());
  if (args.flag("json")) {
    std::cout << j.str() << "\n";
  } else {
    for (const auto& [k, v] : m) std::cout << k << ": " << v << "\n";
  }
  return 0;
}

// --experiment's configuration, with each kind's defaults.
ExperimentConfig experimentConfig(const Args& args, const Config& config) {
  const Scene& scene = config.scene;
  ExperimentConfig cfg;
  const std::optional<ExperimentKind> kind = experimentNamed(args.text("experiment"));
  if (!kind) throw UsageError("--experiment must be ablation, monotone, nonmonotone or soak");
  cfg.kind = *kind;
  const bool soak = cfg.kind == ExperimentKind::Soak;
  const std::string default_objects = cfg.kind == ExperimentKind::Ablation      ? "7-10"
                                      : cfg.kind == ExperimentKind::NonMonotone ? "9-12"
                                                                                : "6-12";
  cfg.objects = args.range("objects", default_objects);
  for (int n : cfg.objects)
    if (n < 1 || n > static_cast<int>(scene.goal_cells.size()))
      throw UsageError("--objects must lie in 1.." + std::to_string(scene.goal_cells.size()));
  cfg.instances = args.integer("instances", 20);
  cfg.time_limit = args.number("time-limit", soak                                      ? config.planner.time_limit
                                             : cfg.kind == ExperimentKind::NonMonotone ? 360
                                                                                       : 180);
  cfg.classify_time_limit = args.number("classify-time-limit", 60);
  cfg.methods = args.list("methods", soak ? "CIRS" : "CIRS,DFSDP,mRS");
  cfg.jobs = args.integer("jobs", 2);
  cfg.max_seeds = args.integer("max-seeds", cfg.max_seeds);
  cfg.seed = static_cast<unsigned>(args.integer("seed", 1));
  if (cfg.max_seeds <= 0) throw UsageError("--max-seeds must be positive");
  if (cfg.instances <= 0 || cfg.jobs <= 0 || cfg.time_limit <= 0)
    throw UsageError("--instances, --jobs and --time-limit must be positive");
  for (const auto& m : cfg.methods)
    if (m != "CIRS" && m != "DFSDP" && m != "mRS") throw UsageError("unknown method '" + m + "'");
  return cfg;
}

// The experiment's JSON line: runs, where they were written and, for the soak, its outcome.
std::string experimentJson(const ExperimentConfig& cfg, const std::vector<RunRecord>& records, int instances,
                           const std::string& out, bool plotted) {
  int solved = 0;
  for (const RunRecord& r : records) solved += r.solved();
  Json j;
  j.add("experiment", experimentName(cfg.kind))
      .add("runs", static_cast<int>(records.size()))
      .add("solved", solved)
      .add("instances", instances)
      .add("out", out)
      .add("plots", plotted);
  if (cfg.kind == ExperimentKind::Soak) {
    const SoakSummary s = summarizeSoak(records, cfg.time_limit);
    j.add("invalid", s.invalid)
        .add("crashes", s.crashes)
        .add("unsolved", s.unsolved)
        .add("hit_limit", s.hit_limit)
        .add("worst_overrun_seconds", s.worst_overrun)
        .add("p99_overrun_seconds", s.p99_overrun)
        .add("peak_rss_mb", s.peak_rss_mb);
  }
  return j.str();
}

int run(int argc, char** argv) {
  const Args args(argc, argv,
                  {"experiment", "objects", "instances", "time-limit", "methods", "jobs", "out", "samples", "scene",
                   "cache", "classify-time-limit", "seed", "max-seeds"},
                  {"micro", "json"});
  if (args.flag("micro") == args.has("experiment")) throw UsageError("give exactly one of --micro and --experiment");
  const Context ctx = loadContext(args);
  RoadmapBuildInfo info;
  const LabeledRoadmap roadmap = loadOrBuildRoadmap(ctx.config.roadmapInputs(), ctx.robot,
                                                    args.text("cache", defaultCachePath(ctx.config.roadmap)), false, 0,
                                                    Progress::stderrSink(), info);
  if (args.flag("micro")) return runMicro(args, ctx, roadmap);
  const ExperimentConfig cfg = experimentConfig(args, ctx.config);
  const bool soak = cfg.kind == ExperimentKind::Soak;
  const std::string out = args.text("out", std::string("bench_out/") + experimentName(cfg.kind));
  std::system(("mkdir -p '" + out + "'").c_str());

  std::map<int, SelectionCounts> counts;
  const auto instances =
      soak ? soakInstances(cfg) : selectInstances(ctx.config, ctx.robot, roadmap, cfg, Progress::stderrSink(), &counts);
  const auto records = runExperiment(ctx.config, ctx.robot, roadmap, cfg, instances, Progress::stderrSink());
  if (soak)
    writeSoakCsv(records, cfg.time_limit, out + "/results.csv");
  else
    writeCsv(records, out + "/results.csv");
  const std::string summary = summaryMarkdown(records, cfg, counts);
  std::ofstream(out + "/summary.md") << summary;
  // The soak's figures are its summary; the plots are of the protocol's tables.
  const std::string plot = "/usr/bin/python3 '" + plotScript() + "' '" + out + "/results.csv' '" + out + "' >&2";
  const bool plotted = !soak && std::system(plot.c_str()) == 0;
  if (args.flag("json")) {
    std::cout << experimentJson(cfg, records, static_cast<int>(instances.size()), out, plotted) << "\n";
  } else {
    std::cout << summary << "\nwritten: " << out << "/results.csv, " << out << "/summary.md"
              << (soak      ? ""
                  : plotted ? ", plots"
                            : " (plots failed)")
              << "\n";
  }
  const SoakSummary s = summarizeSoak(records, cfg.time_limit);
  return soak && (s.invalid > 0 || s.crashes > 0) ? 3 : 0;
}

const Register kBench({"bench", "micro-benchmarks and the paper's experiments", kUsage, run});

}  // namespace
}  // namespace shelf::cli
