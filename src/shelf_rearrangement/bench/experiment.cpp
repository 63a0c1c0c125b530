#include "shelf_rearrangement/bench/experiment.h"

#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <utility>

#include "shelf_rearrangement/bench/statistics.h"
#include "shelf_rearrangement/util/parallel.h"

namespace shelf {
namespace {

std::vector<std::unique_ptr<RearrangementPlanner>> planners(const Config& setup,
                                                            std::shared_ptr<const RobotModel> robot,
                                                            const LabeledRoadmap& roadmap, int jobs) {
  std::vector<std::unique_ptr<RearrangementPlanner>> out;
  for (int j = 0; j < jobs; ++j) out.push_back(std::make_unique<RearrangementPlanner>(setup, robot, roadmap));
  return out;
}

double peakResidentMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

std::string soakSummaryMarkdown(const std::vector<RunRecord>& records, const ExperimentConfig& config);

}  // namespace

const char* experimentName(ExperimentKind kind) {
  switch (kind) {
    case ExperimentKind::Ablation: return "ablation";
    case ExperimentKind::Monotone: return "monotone";
    case ExperimentKind::NonMonotone: return "nonmonotone";
    case ExperimentKind::Soak: return "soak";
  }
  return "";
}

std::optional<ExperimentKind> experimentNamed(const std::string& name) {
  for (ExperimentKind k :
       {ExperimentKind::Ablation, ExperimentKind::Monotone, ExperimentKind::NonMonotone, ExperimentKind::Soak})
    if (name == experimentName(k)) return k;
  return std::nullopt;
}

SeedVerdict classifySeed(const PlanResult& monotone_solve) {
  if (monotone_solve.unsolvable()) return SeedVerdict::Ungraspable;
  if (monotone_solve.solved()) return SeedVerdict::Monotone;
  return monotone_solve.status == PlanStatus::NoMonotonePlan ? SeedVerdict::NonMonotone : SeedVerdict::Undecided;
}

namespace {

void tally(SelectionCounts& c, SeedVerdict v) {
  ++c.seeds;
  switch (v) {
    case SeedVerdict::Monotone: ++c.monotone; break;
    case SeedVerdict::NonMonotone: ++c.nonmonotone; break;
    case SeedVerdict::Ungraspable: ++c.ungraspable; break;
    case SeedVerdict::Undecided: ++c.undecided; break;
  }
}

}  // namespace

std::vector<ClassifiedInstance> selectInstances(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                                const LabeledRoadmap& roadmap, const ExperimentConfig& config,
                                                const Progress::Sink& progress,
                                                std::map<int, SelectionCounts>* counts) {
  const SeedVerdict wanted =
      config.kind == ExperimentKind::NonMonotone ? SeedVerdict::NonMonotone : SeedVerdict::Monotone;
  const int jobs = std::max(1, config.jobs);
  auto pool = planners(setup, robot, roadmap, jobs);
  std::vector<ClassifiedInstance> chosen;
  Progress bar("classifying", static_cast<long>(config.objects.size()) * config.instances, progress);
  for (int n : config.objects) {
    std::vector<ClassifiedInstance> found;
    // Seeds are classified in batches of `jobs`; the first `instances` hits in seed order win,
    // so the selection does not depend on the thread count.
    for (int base = 1; base <= config.max_seeds && static_cast<int>(found.size()) < config.instances; base += jobs) {
      std::vector<std::optional<SeedVerdict>> verdict(jobs);  // none: beyond max_seeds
      parallelFor(jobs, jobs, [&](int t, int i) {
        const unsigned seed = static_cast<unsigned>(base + i);
        if (static_cast<int>(seed) > config.max_seeds) return;
        PlanRequest req;
        req.method = "CIRS";
        req.local_only = true;
        req.time_limit = config.classify_time_limit;
        verdict[i] = classifySeed(pool[t]->plan(generateInstance(setup.scene, n, seed), req));
      });
      for (int i = 0; i < jobs && static_cast<int>(found.size()) < config.instances; ++i) {
        if (!verdict[i]) continue;
        if (counts) tally((*counts)[n], *verdict[i]);
        if (*verdict[i] == wanted) {
          found.push_back({n, static_cast<unsigned>(base + i)});
          bar.tick();
        }
      }
    }
    chosen.insert(chosen.end(), found.begin(), found.end());
  }
  bar.finish();
  return chosen;
}

std::vector<ExperimentJob> experimentJobs(const ExperimentConfig& config,
                                          const std::vector<ClassifiedInstance>& instances) {
  std::vector<ExperimentJob> jobs;
  for (const ClassifiedInstance& inst : instances)
    for (const std::string& m : config.methods) {
      jobs.push_back({inst, m, true});
      if (config.kind == ExperimentKind::Ablation) jobs.push_back({inst, m, false});
    }
  return jobs;
}

std::vector<RunRecord> runExperiment(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                     const LabeledRoadmap& roadmap, const ExperimentConfig& config,
                                     const std::vector<ClassifiedInstance>& instances, const Progress::Sink& progress) {
  const bool ablation = config.kind == ExperimentKind::Ablation;
  std::vector<ExperimentJob> jobs;
  const std::vector<ExperimentJob> all = experimentJobs(config, instances);
  for (std::size_t i = 0; i < all.size(); ++i)
    if (inShard(config, i)) jobs.push_back(all[i]);
  const int threads = std::max(1, config.jobs);
  auto pool = planners(setup, robot, roadmap, threads);
  std::vector<RunRecord> records(jobs.size());
  Progress bar(experimentName(config.kind), static_cast<long>(jobs.size()), progress);
  parallelFor(static_cast<int>(jobs.size()), threads, [&](int t, int i) {
    const ExperimentJob& job = jobs[i];
    PlanRequest req;
    req.method = job.method;
    req.local_only = ablation || config.kind == ExperimentKind::Monotone;
    req.labeled = job.labeled;
    req.time_limit = config.time_limit;
    RunRecord& rec = records[i];
    rec.experiment = config.kind;
    rec.objects = job.instance.objects;
    rec.seed = job.instance.seed;
    rec.method = job.method;
    rec.labeled = job.labeled;
    // An exception escaping one run is recorded as that run's crash (status Error); the other
    // runs go on.
    try {
      const PlanResult r = pool[t]->plan(generateInstance(setup.scene, job.instance.objects, job.instance.seed), req);
      rec.method = r.method;
      rec.status = r.status;
      rec.stats = r.stats;
    } catch (const std::exception& e) {
      rec.error = e.what();
    } catch (...) {
      rec.error = "an exception not derived from std::exception";
    }
    rec.peak_rss_mb = peakResidentMb();
    bar.tick();
  });
  bar.finish();
  return records;
}

namespace {

// The columns of results.csv as f(column, value): the run, its outcome, its figures.
template <class F>
void forEachColumn(const RunRecord& r, F&& f) {
  f("experiment", experimentName(r.experiment));
  f("objects", r.objects);
  f("seed", r.seed);
  f("method", r.method);
  f("labeled", r.labeled);
  f("solved", r.solved());
  f("validated", r.solved());
  r.stats.forEachField([&](const char* /*key*/, const char* column, const auto& value) {
    if (column) f(column, value);
  });
}

}  // namespace

void writeCsv(const std::vector<RunRecord>& records, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  const char* separator = "";
  forEachColumn(RunRecord(), [&](const char* column, const auto&) { out << std::exchange(separator, ",") << column; });
  out << '\n';
  out << std::setprecision(6);
  for (const RunRecord& r : records) {
    separator = "";
    forEachColumn(r, [&](const char*, const auto& value) { out << std::exchange(separator, ",") << value; });
    out << '\n';
  }
}

namespace {

using Runs = std::vector<const RunRecord*>;

// What the summary's tables read: the runs grouped by (objects, method, labeled), the methods in
// the order they first appear, and what the experiment's kind adds to the tables.
struct SummaryInput {
  SummaryInput(const std::vector<RunRecord>& records, const ExperimentConfig& config)
      : records(records),
        config(config),
        label_modes(config.kind == ExperimentKind::Ablation ? std::vector<bool>{false, true} : std::vector<bool>{true}),
        compares_labels(config.kind == ExperimentKind::Ablation),
        reports_buffers(config.kind == ExperimentKind::NonMonotone) {
    for (const RunRecord& r : records) {
      groups[{r.objects, r.method, r.labeled}].push_back(&r);
      if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
    }
  }
  const Runs& runs(int objects, const std::string& method, bool labeled) const {
    static const Runs none;
    const auto it = groups.find({objects, method, labeled});
    return it == groups.end() ? none : it->second;
  }

  const std::vector<RunRecord>& records;
  const ExperimentConfig& config;
  std::map<std::tuple<int, std::string, bool>, Runs> groups;
  std::vector<std::string> methods;
  std::vector<bool> label_modes;  // the ablation's columns without and with labels; else labeled only
  bool compares_labels;           // the ablation: its speed-up of the labels
  bool reports_buffers;           // non-monotone: buffer columns and figures
};

void writeIntroduction(std::ostream& md, const SummaryInput& in, const std::map<int, SelectionCounts>& counts) {
  const ExperimentConfig& config = in.config;
  md << "# " << experimentName(config.kind) << " experiment\n\n";
  if (config.shards > 1)
    md << "Slice " << config.shard << " of " << config.shards
       << " (its runs only; `rearrange bench merge` joins the slices).\n\n";
  md << "Time limit " << config.time_limit << " s per run, up to " << config.instances
     << " instances per object count (seeds in order, classified by a complete monotone CIRS solve), " << config.jobs
     << " runs in parallel. Cells: mean seconds of the solved runs (median in brackets) / "
        "success rate; every solved run passed the independent validator.";
  if (in.reports_buffers)
    md << " Buffers: mean over the solved runs (in brackets the mean lower bound on the buffers these "
          "instances need on the roadmap's paths: the relaxation PERTS computes, at least 1 where the complete "
          "monotone search found no plan; the grasp model's thorough moves may do with fewer).";
  md << "\n\n";
  if (!counts.empty()) {
    md << "Seeds classified per object count: monotone / non-monotone / an object ungraspable where it stands "
          "(unsolvable, skipped) / undecided within "
       << config.classify_time_limit << " s:";
    for (const auto& [n, c] : counts)
      md << ' ' << n << ": " << c.seeds << " seeds, " << c.monotone << " / " << c.nonmonotone << " / " << c.ungraspable
         << " / " << c.undecided << ';';
    md << "\n\n";
  }
}

// "mean (median) / success%" of a cell's runs; no time without a solved run.
void writeTimeCell(std::ostream& md, const Runs& runs) {
  std::vector<double> t;
  for (const RunRecord* r : runs)
    if (r->solved()) t.push_back(r->stats.planning_seconds);
  md << ' ';
  if (!t.empty())
    md << mean(t) << " (" << median(t) << ")";
  else
    md << "–";  // no solved run: no time to show
  md << " / " << (runs.empty() ? 0.0 : 100.0 * t.size() / runs.size()) << "% |";
}

// Mean buffers of the solved runs, with the mean lower bound when every one of them has one.
void writeBuffersCell(std::ostream& md, const Runs& runs) {
  std::vector<double> b, bound;
  for (const RunRecord* r : runs)
    if (r->solved()) {
      b.push_back(r->stats.buffers);
      if (r->stats.buffer_lower_bound >= 0) bound.push_back(r->stats.buffer_lower_bound);
    }
  if (b.empty())
    md << " – |";
  else if (bound.size() == b.size())
    md << ' ' << mean(b) << " (≥ " << mean(bound) << ") |";
  else
    md << ' ' << mean(b) << " |";
}

// The paper's table: a row per object count, a time cell per method (and label mode), then
// the buffers per method for the non-monotone experiment.
void writeMainTable(std::ostream& md, const SummaryInput& in) {
  md << "| objects | instances |";
  for (const auto& m : in.methods)
    for (bool l : in.label_modes) md << ' ' << m << (in.compares_labels ? (l ? " w/" : " w/o") : "") << " |";
  if (in.reports_buffers)
    for (const auto& m : in.methods) md << ' ' << m << " buffers |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < in.methods.size() * in.label_modes.size(); ++i) md << "---|";
  if (in.reports_buffers)
    for (std::size_t i = 0; i < in.methods.size(); ++i) md << "---|";
  md << "\n";
  for (int n : in.config.objects) {
    std::size_t count = 0;
    for (const auto& m : in.methods) count = std::max(count, in.runs(n, m, true).size());
    if (count == 0) continue;
    md << "| " << n << " | " << count << " |";
    for (const auto& m : in.methods)
      for (bool l : in.label_modes) writeTimeCell(md, in.runs(n, m, l));
    if (in.reports_buffers)
      for (const auto& m : in.methods) writeBuffersCell(md, in.runs(n, m, true));
    md << "\n";
  }
}

void writeLabelSpeedUp(std::ostream& md, const SummaryInput& in) {
  md << "\nSpeed-up of the labels (1 - mean time with / mean time without, over runs solved both ways):\n\n";
  for (const auto& m : in.methods) {
    double with = 0, without = 0;
    int pairs = 0;
    // Runs the non-labeled mode did not finish count at the time limit: a lower bound.
    double with_all = 0, without_bound = 0;
    int labeled_runs = 0;
    for (int n : in.config.objects)
      for (const RunRecord* r : in.runs(n, m, true))
        for (const RunRecord* s : in.runs(n, m, false)) {
          if (r->seed != s->seed || !r->solved()) continue;
          with_all += r->stats.planning_seconds;
          without_bound += s->solved() ? s->stats.planning_seconds : in.config.time_limit;
          ++labeled_runs;
          if (!s->solved()) continue;
          with += r->stats.planning_seconds;
          without += s->stats.planning_seconds;
          ++pairs;
        }
    const auto runs = [](int n) { return std::to_string(n) + (n == 1 ? " run" : " runs"); };
    md << "- " << m << ": ";
    if (pairs && without > 0)
      md << 100.0 * (1.0 - with / without) << "% over " << runs(pairs) << " solved both ways";
    else
      md << "no run solved both ways";
    md << "; at least " << (without_bound > 0 ? 100.0 * (1.0 - with_all / without_bound) : 0.0) << "% over the "
       << runs(labeled_runs) << " solved with labels (unfinished runs without counted at the limit)\n";
  }
}

// Per method, the mean of a figure over its solved runs.
void writeMeansOverSolved(std::ostream& md, const SummaryInput& in, const char* title, int PlanStatistics::*field) {
  md << '\n' << title << ':';
  for (const auto& m : in.methods) {
    std::vector<double> v;
    for (const RunRecord& r : in.records)
      if (r.method == m && r.solved()) v.push_back(r.stats.*field);
    md << ' ' << m << ' ' << mean(v) << ';';
  }
}

// Per method, the solved runs whose plan has no more buffers than a bound on the same run (runs
// with the relaxation's bound), and optionally the bound's mean over them.
void writeRunsAtBound(std::ostream& md, const SummaryInput& in, const char* title,
                      int (*bound_of)(const PlanStatistics&), bool with_mean) {
  md << '\n' << title << ':';
  for (const auto& m : in.methods) {
    int tight = 0;
    std::vector<double> bounds;
    for (const RunRecord& r : in.records)
      if (r.method == m && r.solved() && r.stats.buffer_lower_bound >= 0) {
        bounds.push_back(bound_of(r.stats));
        tight += r.stats.buffers <= bounds.back();
      }
    md << ' ' << m << ' ' << tight << " of " << bounds.size();
    if (with_mean) md << " (" << mean(bounds) << ")";
    md << ';';
  }
}

// The instances are classified by the complete monotone search on the roadmap; the grasp
// model's thorough moves may still find a plan without buffers for some of them.
void writeBufferFreeBeyondRoadmap(std::ostream& md, const SummaryInput& in) {
  md << "\nSolved runs without buffers although the monotone search on the roadmap found no plan (the grasp "
        "model's thorough moves did):";
  for (const auto& m : in.methods) {
    int free = 0, solved = 0;
    for (const RunRecord& r : in.records)
      if (r.method == m && r.solved()) {
        ++solved;
        free += r.stats.buffers == 0 && r.stats.buffer_lower_bound >= 1;
      }
    md << ' ' << m << ' ' << free << " of " << solved << ';';
  }
}

// Per method and object count, the solved runs whose plan has no more buffers than the proven
// bound (proven_buffer_bound): no plan of PERTS's moves has fewer, so these plans are optimal;
// then those at or below the larger of it and the roadmap's bound (optimal on the roadmap's paths).
void writeProvenOptimal(std::ostream& md, const SummaryInput& in) {
  const auto line = [&](const char* title, int (*bound_of)(const PlanStatistics&)) {
    md << title;
    for (const auto& m : in.methods) {
      md << ' ' << m;
      const char* separator = "";
      for (int n : in.config.objects) {
        int proven = 0, solved = 0;
        for (const RunRecord* r : in.runs(n, m, true))
          if (r->solved() && r->stats.proven_buffer_bound >= 0) {
            ++solved;
            proven += r->stats.buffers <= bound_of(r->stats);
          }
        if (!solved) continue;
        md << separator << ' ' << n << ": " << proven << " of " << solved;
        separator = ",";
      }
      md << ';';
    }
  };
  line("\nSolved runs proven optimal (no plan of PERTS's moves with fewer buffers exists), per object count:",
       [](const PlanStatistics& s) { return s.proven_buffer_bound; });
  line(
      "\nSolved runs proven optimal on the roadmap's paths (the proven bound, or the roadmap's where larger), per "
      "object count:",
      [](const PlanStatistics& s) { return std::max(s.proven_buffer_bound, s.buffer_lower_bound); });
}

void writeBufferFigures(std::ostream& md, const SummaryInput& in) {
  writeMeansOverSolved(md, in, "Mean buffers over all solved runs", &PlanStatistics::buffers);
  writeMeansOverSolved(md, in, "Mean buffer visits removed from PERTS's first plan (solved runs)",
                       &PlanStatistics::buffers_dropped);
  writeRunsAtBound(
      md, in, "Solved runs whose plan has as few buffers as the grasp relaxation allows (its bound, averaged)",
      [](const PlanStatistics& s) { return s.relaxation_buffer_bound; }, true);
  writeRunsAtBound(
      md, in,
      "Solved runs whose plan has no more buffers than the roadmap's moves need (the relaxation's bound, at "
      "least 1 where the complete monotone search on the roadmap found no plan; averaged)",
      [](const PlanStatistics& s) { return s.buffer_lower_bound; }, true);
  // The grasp model's count holds for PERTS's moves on this motion layer: with the moves it
  // planned and saw fail left out, no plan with fewer buffers was left in the model.
  writeRunsAtBound(
      md, in,
      "Solved runs whose plan has as few buffers as PERTS's moves allow here (the grasp model found none "
      "with fewer, the moves the motion layer failed left out; averaged)",
      [](const PlanStatistics& s) { return std::max(s.relaxation_buffer_bound, s.model_buffer_bound); }, true);
  writeBufferFreeBeyondRoadmap(md, in);
  writeProvenOptimal(md, in);
  md << "\n";
}

void writeMotionQueriesPerObject(std::ostream& md, const SummaryInput& in) {
  md << "\nMotion queries per object moved (solved runs):";
  for (const auto& m : in.methods) {
    double q = 0, a = 0;
    for (const RunRecord& r : in.records)
      if (r.method == m && r.solved() && r.labeled) {
        q += r.stats.motion.motion_queries;
        a += r.stats.actions;
      }
    md << ' ' << m << ' ' << (a > 0 ? q / a : 0.0) << ';';
  }
  md << "\n";
}

void writeExecutionSeconds(std::ostream& md, const SummaryInput& in) {
  md << "\nMean execution seconds (the timed trajectory's duration) of the solved plans, per object count:";
  for (int n : in.config.objects) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(2);
    for (const auto& m : in.methods) {
      const Runs& runs = in.runs(n, m, true);
      if (runs.empty()) continue;
      std::vector<double> v;
      for (const RunRecord* r : runs)
        if (r->solved()) v.push_back(r->stats.execution_seconds);
      line << (line.tellp() > 0 ? ", " : " ") << m << ' ';
      if (v.empty())
        line << "–";  // no solved run
      else
        line << mean(v);
    }
    if (line.tellp() > 0) md << ' ' << n << ':' << line.str() << ';';
  }
  md << "\n";
}

// The held object over every solved plan: how far it tilted, how close to the surface it came
// while carried (the validator's figures).
void writeHeldObject(std::ostream& md, const SummaryInput& in) {
  md << "\nHeld object over the solved plans, largest tilt from upright / smallest height above the surface "
        "while carried:";
  for (const auto& m : in.methods) {
    double tilt = -1.0, clearance = std::numeric_limits<double>::infinity();
    for (const RunRecord& r : in.records)
      if (r.method == m && r.solved()) {
        tilt = std::max(tilt, r.stats.max_held_tilt_deg);
        if (r.stats.min_held_clearance_mm >= 0.0) clearance = std::min(clearance, r.stats.min_held_clearance_mm);
      }
    if (tilt < 0.0) continue;
    std::ostringstream figures;
    figures << std::fixed << std::setprecision(2) << tilt << " deg / " << clearance << " mm";
    md << ' ' << m << ' ' << figures.str() << ';';
  }
  md << "\n";
}

void writeSamplingQueries(std::ostream& md, const SummaryInput& in) {
  md << "\nSampling-planner queries of the thorough moves, all runs (paths found):";
  for (const auto& m : in.methods) {
    long asked = 0, found = 0;
    for (const RunRecord& r : in.records)
      if (r.method == m) {
        asked += r.stats.motion.sampling_queries;
        found += r.stats.motion.sampling_solved;
      }
    md << ' ' << m << ' ' << asked << " (" << found << ");";
  }
  md << "\n";
}

}  // namespace

std::string summaryMarkdown(const std::vector<RunRecord>& records, const ExperimentConfig& config,
                            const std::map<int, SelectionCounts>& counts) {
  if (config.kind == ExperimentKind::Soak) return soakSummaryMarkdown(records, config);
  const SummaryInput in(records, config);
  std::ostringstream md;
  md << std::fixed << std::setprecision(2);
  writeIntroduction(md, in, counts);
  writeMainTable(md, in);
  if (in.compares_labels) writeLabelSpeedUp(md, in);
  if (in.reports_buffers) writeBufferFigures(md, in);
  writeMotionQueriesPerObject(md, in);
  writeExecutionSeconds(md, in);
  writeHeldObject(md, in);
  if (in.reports_buffers) writeSamplingQueries(md, in);
  return md.str();
}

std::vector<ClassifiedInstance> soakInstances(const ExperimentConfig& config) {
  if (config.objects.empty()) return {};
  std::mt19937 rng(config.seed);
  std::uniform_int_distribution<std::size_t> count(0, config.objects.size() - 1);
  std::uniform_int_distribution<unsigned> seed(kSoakFirstSeed, kSoakLastSeed);
  std::vector<ClassifiedInstance> out;
  std::set<std::pair<int, unsigned>> drawn;
  while (static_cast<int>(out.size()) < config.instances) {
    const int n = config.objects[count(rng)];
    const unsigned k = seed(rng);
    if (drawn.insert({n, k}).second) out.push_back({n, k});
  }
  return out;
}

SoakSummary summarizeSoak(const std::vector<RunRecord>& records, double time_limit) {
  SoakSummary s;
  std::vector<double> overruns;
  for (const RunRecord& r : records) {
    ++s.runs;
    s.peak_rss_mb = std::max(s.peak_rss_mb, r.peak_rss_mb);
    if (r.status == PlanStatus::Error) {
      ++s.crashes;
      s.crash_messages.push_back(std::to_string(r.objects) + " objects seed " + std::to_string(r.seed) + ": " +
                                 r.error);
      continue;
    }
    if (r.solved())
      ++s.solved;
    else if (planFound(r.status))
      ++s.invalid;
    else {
      ++s.unsolved;
      s.unsolvable += provedUnsolvable(r.status);
    }
    const double seconds = r.stats.planning_seconds;
    overruns.push_back(std::max(0.0, seconds - time_limit));
    if (seconds >= time_limit) {
      ++s.hit_limit;
      s.worst_seconds_at_limit = std::max(s.worst_seconds_at_limit, seconds);
    }
  }
  s.worst_overrun = overruns.empty() ? 0.0 : *std::max_element(overruns.begin(), overruns.end());
  s.p99_overrun = percentile(overruns, 99.0);
  return s;
}

void writeSoakCsv(const std::vector<RunRecord>& records, double time_limit, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "objects,seed,method,solved,found,validated,unsolvable,crashed,planning_seconds,overrun_seconds,actions,"
         "buffers,motion_queries,peak_rss_mb,error\n";
  out << std::setprecision(6);
  for (const RunRecord& r : records) {
    std::string error;  // one CSV field: quoted, inner quotes doubled, on one line
    for (char c : r.error) error += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    const double seconds = r.stats.planning_seconds;
    out << r.objects << ',' << r.seed << ',' << r.method << ',' << r.solved() << ',' << planFound(r.status) << ','
        << r.solved() << ',' << provedUnsolvable(r.status) << ',' << (r.status == PlanStatus::Error) << ',' << seconds
        << ',' << std::max(0.0, seconds - time_limit) << ',' << r.stats.actions << ',' << r.stats.buffers << ','
        << r.stats.motion.motion_queries << ',' << r.peak_rss_mb << ",\"" << error << "\"\n";
  }
}

namespace {

std::string soakSummaryMarkdown(const std::vector<RunRecord>& records, const ExperimentConfig& config) {
  const SoakSummary s = summarizeSoak(records, config.time_limit);
  std::ostringstream md;
  md << std::fixed << std::setprecision(3);
  md << "# soak\n\n" << s.runs << " runs of PERTS over";
  for (const std::string& m : config.methods) md << ' ' << m;
  md << " on " << config.instances << " instances drawn with seed " << config.seed << " (object counts uniform over "
     << config.objects.front() << "-" << config.objects.back() << ", instance seeds in " << kSoakFirstSeed << ".."
     << kSoakLastSeed << "), time limit " << config.time_limit << " s, " << config.jobs
     << " runs in parallel. Every plan goes through the independent validator; "
        "planning_seconds runs from the request to the smoothed plan, the validation after it excluded.\n\n"
     << "| runs | solved | invalid | crashes | unsolved (proved no plan) | hit the limit | worst overrun s | p99 "
        "overrun s | longest run at the limit s | peak memory MB |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n"
     << "| " << s.runs << " | " << s.solved << " | " << s.invalid << " | " << s.crashes << " | " << s.unsolved << " ("
     << s.unsolvable << ") | " << s.hit_limit << " | " << s.worst_overrun << " | " << s.p99_overrun << " | "
     << s.worst_seconds_at_limit << " | " << std::setprecision(0) << s.peak_rss_mb << " |\n";
  if (!s.crash_messages.empty()) {
    md << "\nCrashes:\n";
    for (const std::string& m : s.crash_messages) md << "- " << m << "\n";
  }
  return md.str();
}

}  // namespace

}  // namespace shelf
