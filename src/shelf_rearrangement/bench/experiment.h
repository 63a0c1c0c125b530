#pragma once
#include <map>
#include <string>
#include <vector>

#include "shelf_rearrangement/task/planning.h"
#include "shelf_rearrangement/util/progress.h"

namespace shelf {

// The paper's experiment protocol (section V), shared by `rearrange bench` and the tests.
// Instances are drawn from seeds 1, 2, ... per object count and classified by a complete
// monotone solve (CIRS alone, one move per object): the monotone and ablation experiments keep
// the first `instances` monotone ones, the non-monotone experiment the first that are not.
struct ExperimentConfig {
  std::string kind = "monotone";  // ablation | monotone | nonmonotone | soak
  std::vector<int> objects{6, 7, 8, 9, 10, 11, 12};
  int instances = 20;
  double time_limit = 180.0;
  std::vector<std::string> methods{"CIRS", "DFSDP", "mRS"};
  int jobs = 2;
  double classify_time_limit = 60.0;  // for the monotone classification solve
  int max_seeds = 400;                // seeds tried per object count before giving up
  unsigned seed = 1;                  // soak: seeds the draw of its instances
};

// What the classification found per object count: seeds drawn, and how they fell. Instances in
// which an object has no grasp where it stands are unsolvable for any planner and are skipped.
struct SelectionCounts {
  int seeds = 0, monotone = 0, nonmonotone = 0, ungraspable = 0, undecided = 0;
};

struct RunRecord {
  std::string experiment;
  int objects = 0;
  unsigned seed = 0;
  std::string method;  // as reported, e.g. "PERTS(CIRS)"
  bool labeled = true;
  bool solved = false;
  bool validated = false;
  double seconds = 0.0;
  double execution_seconds = 0.0;  // the plan's trajectory duration (solved runs)
  int actions = 0;
  int buffers = 0;
  int buffers_dropped = 0;
  int buffer_lower_bound = -1;  // -1: not computed
  int model_buffer_bound = -1;  // fewest buffers the grasp model leaves possible (-1: not searched)
  long motion_queries = 0;
  long moves_tried = 0;
  long sampling_queries = 0;  // asked of the sampling planner by thorough moves
  long sampling_solved = 0;
  bool found = false;       // the planner returned a plan; found && !validated: the validator rejected it
  bool unsolvable = false;  // proved to have no plan
  bool crashed = false;     // an exception escaped the run; `error` holds its message
  std::string error{};
  double peak_rss_mb = 0.0;  // the process's peak resident memory when the run ended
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

// Runs every (instance, method[, labels on/off]) of the experiment on config.jobs threads.
std::vector<RunRecord> runExperiment(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                     const LabeledRoadmap& roadmap, const ExperimentConfig& config,
                                     const std::vector<ClassifiedInstance>& instances, const Progress::Sink& progress);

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
