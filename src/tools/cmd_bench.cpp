// `rearrange bench`: micro-benchmarks of the motion layer, and the paper's experiments.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "cli.h"
#include "shelf_rearrangement/bench/experiment.h"
#include "shelf_rearrangement/bench/experiment_files.h"
#include "shelf_rearrangement/bench/micro.h"

namespace shelf::cli {
namespace {

const char* kUsage =
    "rearrange bench --micro [--samples N] [--objects N] [--json]\n"
    "rearrange bench --experiment ablation|monotone|nonmonotone [--objects 6-12] [--instances N]\n"
    "                [--time-limit S] [--methods CIRS,DFSDP,mRS] [--jobs J] [--out DIR]\n"
    "                [--classify-time-limit S] [--max-seeds K] [--shard I/N] [--json]\n"
    "rearrange bench merge DIR... [--out DIR] [--json]\n"
    "rearrange bench --experiment soak [--instances N] [--time-limit S] [--jobs J] [--seed K]\n"
    "                [--objects 6-12] [--methods CIRS] [--out DIR] [--json]\n"
    "  --micro: medians of labeled and non-labeled A* queries (and of the labeled search alone,\n"
    "  without the exact check of the path), one collision check, one IK solve and one\n"
    "  pick-and-place on random queries in arrangements of --objects objects (default: 12, or the\n"
    "  scene's goal count when smaller; A*: between pre-grasps clear of the objects).\n"
    "  --experiment: the paper's protocol; writes DIR/results.csv, DIR/summary.md and PNG plots\n"
    "  (success and time per object count, with Debian's python3-matplotlib). Seeds 1..K (default\n"
    "  400) per object count are classified until N instances of the wanted kind are found.\n"
    "  --shard I/N: plans only the runs whose index is I-1 modulo N (the classification is\n"
    "  repeated in every slice, the same each time), for a batch engine to run the slices apart;\n"
    "  DIR/experiment.yaml records the settings and the instances selected. `merge` joins the\n"
    "  slices' folders into DIR (default bench_out/merged): results.csv in the order one unsharded\n"
    "  run writes it, summary.md and the plots.\n"
    "  --experiment soak: N distinct instances, unclassified, each planned with PERTS and checked\n"
    "  by the validator. std::mt19937 seeded with K (default 1) draws for each its object count,\n"
    "  uniform over --objects, and its instance seed, uniform in 100000..999999 (no test and no\n"
    "  protocol experiment uses these). Default time limit: the scene's planner.time_limit.\n"
    "  Writes DIR/results.csv (one row per run) and DIR/summary.md: solved, invalid (plans the\n"
    "  validator rejected), crashes (exceptions escaping a run, with their messages), unsolved,\n"
    "  worst and 99th-percentile overrun of the limit, peak resident memory. Exit status 3 when a\n"
    "  plan was invalid or a run crashed.\n"
    "  Common: [--scene FILE] [--cache FILE] [--nodes N] (roadmap.nodes: a smaller roadmap builds in\n"
    "  seconds).";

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
int runMicro(const Args& args, const Context& ctx, const LabeledRoadmap& roadmap, const std::string& cache_path,
             int objects) {
  const auto m = runMicroBenchmarks(ctx.config, ctx.robot, roadmap, cache_path, args.integer("samples", 200),
                                    args.integer("seed", 1), objects);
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
  if (args.has("shard")) {
    if (soak) throw UsageError("--shard is for the ablation, monotone and nonmonotone experiments");
    const std::string text = args.text("shard");
    char slash = 0;
    std::istringstream in(text);
    if (!(in >> cfg.shard >> slash >> cfg.shards) || slash != '/' || !in.eof() || cfg.shard < 1 ||
        cfg.shard > cfg.shards)
      throw UsageError("--shard expects I/N with 1 <= I <= N, got '" + text + "'");
  }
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

// summary.md, the plots and the line on stdout of an experiment's records in `out` (results.csv
// written already).
void writeSummary(const ExperimentConfig& cfg, const std::vector<RunRecord>& records,
                  const std::map<int, SelectionCounts>& counts, const std::string& out, bool json, int instances) {
  const std::string summary = summaryMarkdown(records, cfg, counts);
  std::ofstream(out + "/summary.md") << summary;
  const bool soak = cfg.kind == ExperimentKind::Soak;
  // The soak's figures are its summary; the plots are of the protocol's tables.
  const std::string plot = "/usr/bin/python3 '" + plotScript() + "' '" + out + "/results.csv' '" + out + "' >&2";
  const bool plotted = !soak && std::system(plot.c_str()) == 0;
  if (json) {
    std::cout << experimentJson(cfg, records, instances, out, plotted) << "\n";
  } else {
    std::cout << summary << "\nwritten: " << out << "/results.csv, " << out << "/summary.md"
              << (soak      ? ""
                  : plotted ? ", plots"
                            : " (plots failed)")
              << "\n";
  }
}

// `rearrange bench merge DIR... [--out DIR] [--json]`: the slices of a sharded experiment joined.
int runMerge(int argc, char** argv) {
  std::vector<std::string> folders;
  int first_option = 0;
  while (first_option < argc && std::string(argv[first_option]).rfind("--", 0) != 0)
    folders.push_back(argv[first_option++]);
  const Args args(argc - first_option, argv + first_option, {"out"}, {"json"});
  if (folders.empty()) throw UsageError("merge needs the folders of the slices");
  const MergedExperiment merged = mergeShards(folders);
  const std::string out = args.text("out", "bench_out/merged");
  std::system(("mkdir -p '" + out + "'").c_str());
  writeCsv(merged.records, out + "/results.csv");
  writeExperimentFile(merged.record, out + "/experiment.yaml");
  writeSummary(merged.record.config, merged.records, merged.record.counts, out, args.flag("json"),
               static_cast<int>(merged.record.instances.size()));
  return 0;
}

int run(int argc, char** argv) {
  if (argc > 0 && std::string(argv[0]) == "merge") return runMerge(argc - 1, argv + 1);
  const Args args(argc, argv,
                  {"experiment", "objects", "instances", "time-limit", "methods", "jobs", "out", "samples", "scene",
                   "cache", "classify-time-limit", "seed", "max-seeds", "shard", "nodes"},
                  {"micro", "json"});
  if (args.flag("micro") == args.has("experiment")) throw UsageError("give exactly one of --micro and --experiment");
  const Context ctx = loadContext(args);
  // Checked before the roadmap, which may take minutes to build.
  const int most = static_cast<int>(ctx.config.scene.goal_cells.size());
  const int micro_objects = args.flag("micro") ? args.integer("objects", std::min(12, most)) : 0;
  if (args.flag("micro") && (micro_objects < 1 || micro_objects > most))
    throw UsageError("--objects must lie in 1.." + std::to_string(most));
  RoadmapBuildInfo info;
  const std::string cache_path = args.text("cache", defaultCachePath(ctx.config.roadmapInputs(), *ctx.robot));
  const LabeledRoadmap roadmap =
      loadOrBuildRoadmap(ctx.config.roadmapInputs(), ctx.robot, cache_path, false, 0, Progress::stderrSink(), info);
  if (args.flag("micro")) return runMicro(args, ctx, roadmap, cache_path, micro_objects);
  const ExperimentConfig cfg = experimentConfig(args, ctx.config);
  const bool soak = cfg.kind == ExperimentKind::Soak;
  const std::string out = args.text("out", std::string("bench_out/") + experimentName(cfg.kind));
  std::system(("mkdir -p '" + out + "'").c_str());

  std::map<int, SelectionCounts> counts;
  const auto instances =
      soak ? soakInstances(cfg) : selectInstances(ctx.config, ctx.robot, roadmap, cfg, Progress::stderrSink(), &counts);
  const auto records = runExperiment(ctx.config, ctx.robot, roadmap, cfg, instances, Progress::stderrSink());
  if (soak) {
    writeSoakCsv(records, cfg.time_limit, out + "/results.csv");
  } else {
    writeCsv(records, out + "/results.csv");
    writeExperimentFile({cfg, instances, counts}, out + "/experiment.yaml");
  }
  writeSummary(cfg, records, counts, out, args.flag("json"), static_cast<int>(instances.size()));
  const SoakSummary s = summarizeSoak(records, cfg.time_limit);
  return soak && (s.invalid > 0 || s.crashes > 0) ? 3 : 0;
}

const Register kBench({"bench", "micro-benchmarks and the paper's experiments", kUsage, run});

}  // namespace
}  // namespace shelf::cli
