#include "shelf_rearrangement/bench/experiment.h"
#include "shelf_rearrangement/bench/statistics.h"

#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include "shelf_rearrangement/util/parallel.h"

namespace shelf {
namespace {

struct Job {
  ClassifiedInstance instance;
  std::string method;
  bool labeled = true;
};

std::vector<std::unique_ptr<RearrangementPlanner>> planners(const Config& setup, std::shared_ptr<const RobotModel> robot,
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

std::vector<ClassifiedInstance> selectInstances(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                                const LabeledRoadmap& roadmap, const ExperimentConfig& config,
                                                const Progress::Sink& progress, std::map<int, SelectionCounts>* counts) {
  const bool want_monotone = config.kind != "nonmonotone";
  const int jobs = std::max(1, config.jobs);
  auto pool = planners(setup, robot, roadmap, jobs);
  std::vector<ClassifiedInstance> chosen;
  Progress bar("classifying", static_cast<long>(config.objects.size()) * config.instances, progress);
  for (int n : config.objects) {
    std::vector<ClassifiedInstance> found;
    // Seeds are classified in batches of `jobs`; the first `instances` hits in seed order win,
    // so the selection does not depend on the thread count.
    for (int base = 1; base <= config.max_seeds && static_cast<int>(found.size()) < config.instances; base += jobs) {
      std::vector<int> verdict(jobs, -2);  // 1 monotone, 0 not, -1 undecided (time limit), 2 ungraspable
      parallelFor(jobs, jobs, [&](int t, int i) {
        const unsigned seed = static_cast<unsigned>(base + i);
        if (static_cast<int>(seed) > config.max_seeds) return;
        PlanRequest req;
        req.method = "CIRS";
        req.local_only = true;
        req.time_limit = config.classify_time_limit;
        const PlanResult r = pool[t]->plan(generateInstance(setup.scene, n, seed), req);
        verdict[i] = r.unsolvable ? 2 : r.solved ? 1 : (r.message == "no monotone solution" ? 0 : -1);
      });
      for (int i = 0; i < jobs && static_cast<int>(found.size()) < config.instances; ++i) {
        if (verdict[i] == -2) continue;  // beyond max_seeds
        if (counts) {
          SelectionCounts& c = (*counts)[n];
          ++c.seeds;
          (verdict[i] == 1 ? c.monotone : verdict[i] == 0 ? c.nonmonotone : verdict[i] == 2 ? c.ungraspable : c.undecided)++;
        }
        if (verdict[i] == (want_monotone ? 1 : 0)) {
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

std::vector<RunRecord> runExperiment(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                     const LabeledRoadmap& roadmap, const ExperimentConfig& config,
                                     const std::vector<ClassifiedInstance>& instances, const Progress::Sink& progress) {
  std::vector<Job> jobs;
  for (const ClassifiedInstance& inst : instances)
    for (const std::string& m : config.methods) {
      jobs.push_back({inst, m, true});
      if (config.kind == "ablation") jobs.push_back({inst, m, false});
    }
  const int threads = std::max(1, config.jobs);
  auto pool = planners(setup, robot, roadmap, threads);
  std::vector<RunRecord> records(jobs.size());
  Progress bar(config.kind, static_cast<long>(jobs.size()), progress);
  parallelFor(static_cast<int>(jobs.size()), threads, [&](int t, int i) {
    const Job& job = jobs[i];
    PlanRequest req;
    req.method = job.method;
    req.local_only = config.kind == "monotone" || config.kind == "ablation";
    req.labeled = job.labeled;
    req.time_limit = config.time_limit;
    // An exception escaping one run is recorded as that run's crash; the other runs go on.
    PlanResult r;
    std::string error;
    bool crashed = true;
    try {
      r = pool[t]->plan(generateInstance(setup.scene, job.instance.objects, job.instance.seed), req);
      crashed = false;
    } catch (const std::exception& e) {
      error = e.what();
    } catch (...) {
      error = "an exception not derived from std::exception";
    }
    if (crashed) r.method = job.method;
    RunRecord& rec = records[i];
    rec = {config.kind, job.instance.objects, job.instance.seed, r.method, job.labeled, r.solved, r.validated,
           r.planning_seconds, r.execution_seconds, r.actions, r.buffers, r.buffers_dropped, r.buffer_lower_bound, r.model_buffer_bound, r.stats.motion_queries, r.moves_tried,
           r.stats.sampling_queries, r.stats.sampling_solved};
    rec.found = r.found;
    rec.unsolvable = r.unsolvable;
    rec.crashed = crashed;
    rec.error = error;
    rec.peak_rss_mb = peakResidentMb();
    bar.tick();
  });
  bar.finish();
  return records;
}

void writeCsv(const std::vector<RunRecord>& records, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "experiment,objects,seed,method,labeled,solved,validated,seconds,execution_seconds,actions,buffers,buffers_dropped,buffer_lower_bound,model_buffer_bound,motion_queries,moves_tried,sampling_queries,sampling_solved\n";
  out << std::setprecision(6);
  for (const RunRecord& r : records)
    out << r.experiment << ',' << r.objects << ',' << r.seed << ',' << r.method << ',' << r.labeled << ','
        << r.solved << ',' << r.validated << ',' << r.seconds << ',' << r.execution_seconds << ',' << r.actions << ',' << r.buffers << ','
        << r.buffers_dropped << ',' << r.buffer_lower_bound << ',' << r.model_buffer_bound << ',' << r.motion_queries << ',' << r.moves_tried << ','
        << r.sampling_queries << ',' << r.sampling_solved << '\n';
}

std::string summaryMarkdown(const std::vector<RunRecord>& records, const ExperimentConfig& config,
                            const std::map<int, SelectionCounts>& counts) {
  if (config.kind == "soak") return soakSummaryMarkdown(records, config);
  // Group: (objects, method, labeled) -> runs.
  std::map<std::tuple<int, std::string, bool>, std::vector<const RunRecord*>> groups;
  std::vector<std::string> methods;
  for (const RunRecord& r : records) {
    groups[{r.objects, r.method, r.labeled}].push_back(&r);
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
  }
  std::ostringstream md;
  md << std::fixed << std::setprecision(2);
  md << "# " << config.kind << " experiment\n\n"
     << "Time limit " << config.time_limit << " s per run, up to " << config.instances
     << " instances per object count (seeds in order, classified by a complete monotone CIRS solve), "
     << config.jobs << " runs in parallel. Cells: mean seconds of the solved runs (median in brackets) / "
        "success rate; every solved run passed the independent validator.";
  if (config.kind == "nonmonotone")
    md << " Buffers: mean over the solved runs (in brackets the mean lower bound on the buffers these "
          "instances need on the roadmap's paths: the relaxation PERTS computes, at least 1 where the complete "
          "monotone search found no plan; the sampling planner of the thorough moves may do with fewer).";
  md << "\n\n";
  if (!counts.empty()) {
    md << "Seeds classified per object count: monotone / non-monotone / an object ungraspable where it stands "
          "(unsolvable, skipped) / undecided within " << config.classify_time_limit << " s:";
    for (const auto& [n, c] : counts)
      md << ' ' << n << ": " << c.seeds << " seeds, " << c.monotone << " / " << c.nonmonotone << " / " << c.ungraspable
         << " / " << c.undecided << ';';
    md << "\n\n";
  }
  const std::vector<bool> label_modes = config.kind == "ablation" ? std::vector<bool>{false, true} : std::vector<bool>{true};
  md << "| objects | instances |";
  for (const auto& m : methods)
    for (bool l : label_modes) md << ' ' << m << (config.kind == "ablation" ? (l ? " w/" : " w/o") : "") << " |";
  if (config.kind == "nonmonotone")
    for (const auto& m : methods) md << ' ' << m << " buffers |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < methods.size() * label_modes.size(); ++i) md << "---|";
  if (config.kind == "nonmonotone")
    for (std::size_t i = 0; i < methods.size(); ++i) md << "---|";
  md << "\n";
  std::map<std::pair<std::string, bool>, std::vector<double>> all_times;
  for (int n : config.objects) {
    std::size_t count = 0;
    for (const auto& m : methods) count = std::max(count, groups[{n, m, true}].size());
    if (count == 0) continue;
    md << "| " << n << " | " << count << " |";
    for (const auto& m : methods)
      for (bool l : label_modes) {
        const auto& runs = groups[{n, m, l}];
        std::vector<double> t;
        int ok = 0;
        for (const RunRecord* r : runs)
          if (r->solved) {
            ++ok;
            t.push_back(r->seconds);
          }
        all_times[{m, l}].insert(all_times[{m, l}].end(), t.begin(), t.end());
        md << ' ';
        if (ok)
          md << mean(t) << " (" << median(t) << ")";
        else
          md << "–";  // no solved run: no time to show
        md << " / " << (runs.empty() ? 0.0 : 100.0 * ok / runs.size()) << "% |";
      }
    if (config.kind == "nonmonotone")
      for (const auto& m : methods) {
        std::vector<double> b, bound;
        for (const RunRecord* r : groups[{n, m, true}])
          if (r->solved) {
            b.push_back(r->buffers);
            if (r->buffer_lower_bound >= 0) bound.push_back(r->buffer_lower_bound);
          }
        if (b.empty())
          md << " – |";
        else if (bound.size() == b.size())
          md << ' ' << mean(b) << " (≥ " << mean(bound) << ") |";
        else
          md << ' ' << mean(b) << " |";
      }
    md << "\n";
  }
  if (config.kind == "ablation") {
    md << "\nSpeed-up of the labels (1 - mean time with / mean time without, over runs solved both ways):\n\n";
    for (const auto& m : methods) {
      double with = 0, without = 0;
      int pairs = 0;
      for (int n : config.objects) {
        const auto& a = groups[{n, m, true}];
        const auto& b = groups[{n, m, false}];
        for (const RunRecord* r : a)
          for (const RunRecord* s : b)
            if (r->seed == s->seed && r->solved && s->solved) {
              with += r->seconds;
              without += s->seconds;
              ++pairs;
            }
      }
      // Runs the non-labeled mode did not finish count at the time limit: a lower bound.
      double with_all = 0, without_bound = 0;
      int labeled_runs = 0;
      for (int n : config.objects)
        for (const RunRecord* r : groups[{n, m, true}])
          for (const RunRecord* s : groups[{n, m, false}])
            if (r->seed == s->seed && r->solved) {
              with_all += r->seconds;
              without_bound += s->solved ? s->seconds : config.time_limit;
              ++labeled_runs;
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
  if (config.kind == "nonmonotone") {
    const auto meansOverSolved = [&](const char* title, int RunRecord::*field) {
      md << '\n' << title << ':';
      for (const auto& m : methods) {
        std::vector<double> v;
        for (const RunRecord& r : records)
          if (r.method == m && r.solved) v.push_back(r.*field);
        md << ' ' << m << ' ' << mean(v) << ';';
      }
    };
    meansOverSolved("Mean buffers over all solved runs", &RunRecord::buffers);
    meansOverSolved("Mean buffer visits removed from PERTS's first plan (solved runs)", &RunRecord::buffers_dropped);
    // Solved runs whose plan has as many buffers as a bound on the same run (runs with the
    // relaxation's bound), and optionally the bound's mean over them.
    const auto atBound = [&](const char* title, int (*bound_of)(const RunRecord&), bool with_mean) {
      md << '\n' << title << ':';
      for (const auto& m : methods) {
        int tight = 0;
        std::vector<double> bounds;
        for (const RunRecord& r : records)
          if (r.method == m && r.solved && r.buffer_lower_bound >= 0) {
            bounds.push_back(bound_of(r));
            tight += r.buffers == bounds.back();
          }
        md << ' ' << m << ' ' << tight << " of " << bounds.size();
        if (with_mean) md << " (" << mean(bounds) << ")";
        md << ';';
      }
    };
    atBound("Solved runs whose plan has as few buffers as the lower bound allows",
            [](const RunRecord& r) { return r.buffer_lower_bound; }, false);
    // The grasp model's count holds for PERTS's moves on this motion layer: with the moves it
    // planned and saw fail left out, no plan with fewer buffers was left in the model.
    atBound("Solved runs whose plan has as few buffers as PERTS's moves allow here (the grasp model found none "
            "with fewer, the moves the motion layer failed left out; the larger of the two bounds, averaged)",
            [](const RunRecord& r) { return std::max(r.buffer_lower_bound, r.model_buffer_bound); }, true);
    md << "\n";
  }
  md << "\nMotion queries per object moved (solved runs):";
  for (const auto& m : methods) {
    double q = 0, a = 0;
    for (const RunRecord& r : records)
      if (r.method == m && r.solved && r.labeled) {
        q += r.motion_queries;
        a += r.actions;
      }
    md << ' ' << m << ' ' << (a > 0 ? q / a : 0.0) << ';';
  }
  md << "\n";
  md << "\nMean execution seconds (the timed trajectory's duration) of the solved plans, per object count:";
  for (int n : config.objects) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(2);
    for (const auto& m : methods) {
      const auto& runs = groups[{n, m, true}];
      if (runs.empty()) continue;
      std::vector<double> v;
      for (const RunRecord* r : runs)
        if (r->solved) v.push_back(r->execution_seconds);
      line << (line.tellp() > 0 ? ", " : " ") << m << ' ';
      if (v.empty())
        line << "–";  // no solved run
      else
        line << mean(v);
    }
    if (line.tellp() > 0) md << ' ' << n << ':' << line.str() << ';';
  }
  md << "\n";
  if (config.kind == "nonmonotone") {
    md << "\nSampling-planner queries of the thorough moves, all runs (paths found):";
    for (const auto& m : methods) {
      long asked = 0, found = 0;
      for (const RunRecord& r : records)
        if (r.method == m) {
          asked += r.sampling_queries;
          found += r.sampling_solved;
        }
      md << ' ' << m << ' ' << asked << " (" << found << ");";
    }
    md << "\n";
  }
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
    if (r.crashed) {
      ++s.crashes;
      s.crash_messages.push_back(std::to_string(r.objects) + " objects seed " + std::to_string(r.seed) + ": " + r.error);
      continue;
    }
    if (r.solved)
      ++s.solved;
    else if (r.found)
      ++s.invalid;
    else {
      ++s.unsolved;
      s.unsolvable += r.unsolvable;
    }
    overruns.push_back(std::max(0.0, r.seconds - time_limit));
    if (r.seconds >= time_limit) {
      ++s.hit_limit;
      s.worst_seconds_at_limit = std::max(s.worst_seconds_at_limit, r.seconds);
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
    out << r.objects << ',' << r.seed << ',' << r.method << ',' << r.solved << ',' << r.found << ',' << r.validated
        << ',' << r.unsolvable << ',' << r.crashed << ',' << r.seconds << ',' << std::max(0.0, r.seconds - time_limit)
        << ',' << r.actions << ',' << r.buffers << ',' << r.motion_queries << ',' << r.peak_rss_mb << ",\"" << error
        << "\"\n";
  }
}

namespace {

std::string soakSummaryMarkdown(const std::vector<RunRecord>& records, const ExperimentConfig& config) {
  const SoakSummary s = summarizeSoak(records, config.time_limit);
  std::ostringstream md;
  md << std::fixed << std::setprecision(3);
  md << "# soak\n\n"
     << s.runs << " runs of PERTS over";
  for (const std::string& m : config.methods) md << ' ' << m;
  md << " on " << config.instances << " instances drawn with seed " << config.seed
     << " (object counts uniform over " << config.objects.front() << "-" << config.objects.back()
     << ", instance seeds in " << kSoakFirstSeed << ".." << kSoakLastSeed << "), time limit " << config.time_limit
     << " s, " << config.jobs << " runs in parallel. Every plan goes through the independent validator; "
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
