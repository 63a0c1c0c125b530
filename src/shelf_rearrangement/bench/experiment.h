#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shelf_rearrangement/task/planning.h"
#include "shelf_rearrangement/util/progress.h"

namespace shelf {

// The paper's three experiments and the soak (see soakInstances).
enum class ExperimentKind { Ablation, Monotone, NonMonotone, Soak };
const char* experimentName(ExperimentKind kind);  // "ablation", "monotone", "nonmonotone", "soak"
std::optional<ExperimentKind> experimentNamed(const std::string& name);

// The paper's experiment protocol (section V), shared by `rearrange bench` and the tests.
// Instances are drawn from seeds 1, 2, ... per object count and classified by a complete
// monotone solve (CIRS alone, one move per object): the monotone and ablation experiments keep
// the first `instances` monotone ones, the non-monotone experiment the first that are not.
struct ExperimentConfig {
  ExperimentKind kind = ExperimentKind::Monotone;
  std::vector<int> objects{6, 7, 8, 9, 10, 11, 12};
  int instances = 20;
  double time_limit = 180.0;
  std::vector<std::string> methods{"CIRS", "DFSDP", "mRS"};
  int jobs = 2;
  double classify_time_limit = 60.0;  // for the monotone classification solve
  int max_seeds = 400;                // seeds tried per object count before giving up
  unsigned seed = 1;                  // soak: seeds the draw of its instances
  int shard = 1, shards = 1;          // this run plans the runs whose index is shard - 1 modulo shards
};

// How the classification's monotone solve of a seed's instance fell: Undecided when it ended
// otherwise (the time limit, a plan the validator rejected).
enum class SeedVerdict { Monotone, NonMonotone, Ungraspable, Undecided };
SeedVerdict classifySeed(const PlanResult& monotone_solve);

// What the classification found per object count: seeds drawn, and how they fell. Instances in
// which an object has no grasp where it stands are unsolvable for any planner and are skipped.
struct SelectionCounts {
  int seeds = 0, monotone = 0, nonmonotone = 0, ungraspable = 0, undecided = 0;
};

// One run of an experiment: which, how it ended and its figures.
struct RunRecord {
  ExperimentKind experiment = ExperimentKind::Monotone;
  int objects = 0;
  unsigned seed = 0;
  std::string method;  // as reported, e.g. "PERTS(CIRS)"
  bool labeled = true;
  PlanStatus status = PlanStatus::Error;  // Error: an exception escaped the run; `error` holds its message
  PlanStatistics stats;
  std::string error{};
  double peak_rss_mb = 0.0;  // the process's peak resident memory when the run ended
  bool solved() const { return status == PlanStatus::Solved; }
};

struct ClassifiedInstance {
  int objects = 0;
  unsigned seed = 0;
};

// Classifies seeds until `instances` of the wanted class are found for each object count (or
// config.max_seeds are used up); `counts` (optional) receives the tallies per object count.
std::vector<ClassifiedInstance> selectInstances(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                                const LabeledRoadmap& roadmap, const ExperimentConfig& config,
                                                const Progress::Sink& progress,
                                                std::map<int, SelectionCounts>* counts = nullptr);

// One run of an experiment before it ran: an instance, a method, labels on or off.
struct ExperimentJob {
  ClassifiedInstance instance;
  std::string method;
  bool labeled = true;
};
// Every run of the experiment, in the order results.csv lists them.
std::vector<ExperimentJob> experimentJobs(const ExperimentConfig& config,
                                          const std::vector<ClassifiedInstance>& instances);
inline bool inShard(const ExperimentConfig& config, std::size_t job_index) {
  return static_cast<int>(job_index % static_cast<std::size_t>(config.shards)) == config.shard - 1;
}

// Runs every (instance, method[, labels on/off]) of the experiment, of its shard, on config.jobs
// threads.
std::vector<RunRecord> runExperiment(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                     const LabeledRoadmap& roadmap, const ExperimentConfig& config,
                                     const std::vector<ClassifiedInstance>& instances, const Progress::Sink& progress);

// results.csv: a row per run, its columns the run, its outcome and the figures that
// PlanStatistics::forEachField names a column for.
void writeCsv(const std::vector<RunRecord>& records, const std::string& path);
// The soak's runs, one row each: outcome, planning seconds, overrun of the limit, memory, error.
void writeSoakCsv(const std::vector<RunRecord>& records, double time_limit, const std::string& path);
// Tables in the paper's format: mean seconds of solved runs and success rate per N and method;
// buffers for non-monotone; speed-up of labels for the ablation.
std::string summaryMarkdown(const std::vector<RunRecord>& records, const ExperimentConfig& config,
                            const std::map<int, SelectionCounts>& counts = {});

// The soak: config.instances distinct (object count, seed) pairs drawn by std::mt19937(config.seed),
// the count uniform over config.objects, the seed uniform in [kSoakFirstSeed, kSoakLastSeed] --
// seeds that neither the tests nor the paper's protocol (seeds 1..max_seeds) use. Unclassified:
// each is planned with PERTS over config.methods, whatever kind it turns out to be.
constexpr unsigned kSoakFirstSeed = 100000, kSoakLastSeed = 999999;
std::vector<ClassifiedInstance> soakInstances(const ExperimentConfig& config);

struct SoakSummary {
  int runs = 0, solved = 0;
  int invalid = 0;     // a plan the planner returned and the validator rejected
  int crashes = 0;     // an exception escaped the run
  int unsolved = 0;    // the rest: no plan within the limit
  int unsolvable = 0;  // of the unsolved, proved to have no plan
  int hit_limit = 0;   // runs (crashes aside) whose planning_seconds reached the limit
  // Overrun: planning_seconds - time_limit, clamped at 0, over every run but the crashes.
  double worst_overrun = 0.0, p99_overrun = 0.0;
  double worst_seconds_at_limit = 0.0;  // the longest planning_seconds among runs that hit the limit
  double peak_rss_mb = 0.0;
  std::vector<std::string> crash_messages;  // "N objects seed K: what()"
};
SoakSummary summarizeSoak(const std::vector<RunRecord>& records, double time_limit);

}  // namespace shelf
