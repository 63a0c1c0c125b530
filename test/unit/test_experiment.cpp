// Tests of the experiment report: the tables and figures `rearrange bench` writes from its runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "shelf_rearrangement/bench/experiment.h"
#include "shelf_rearrangement/bench/experiment_files.h"
#include "shelf_rearrangement/util/input_error.h"
#include "small_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

RunRecord run(ExperimentKind kind, int objects, unsigned seed, const std::string& method, bool labeled, bool solved,
              double seconds, int buffers = 0, int dropped = 0, int bound = -1, int model_bound = -1) {
  RunRecord r;
  r.experiment = kind;
  r.objects = objects;
  r.seed = seed;
  r.method = method;
  r.labeled = labeled;
  r.status = solved ? PlanStatus::Solved : PlanStatus::TimeLimit;
  r.stats.planning_seconds = seconds;
  r.stats.actions = solved ? objects + buffers : 0;
  r.stats.buffers = buffers;
  r.stats.buffers_dropped = dropped;
  r.stats.relaxation_buffer_bound = r.stats.buffer_lower_bound = bound;
  r.stats.model_buffer_bound = model_bound;
  return r;
}

constexpr ExperimentKind kMonotone = ExperimentKind::Monotone, kAblation = ExperimentKind::Ablation,
                         kNonMonotone = ExperimentKind::NonMonotone, kSoak = ExperimentKind::Soak;

ExperimentConfig configOf(ExperimentKind kind, std::vector<int> objects) {
  ExperimentConfig config;
  config.kind = kind;
  config.objects = std::move(objects);
  return config;
}

// Whether the report holds `part`; the failure shows the whole report.
::testing::AssertionResult contains(const std::string& report, const std::string& part) {
  if (report.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in:\n" << report;
}

}  // namespace

TEST(Experiment, SummaryGivesMeanMedianAndSuccessOfSolvedRuns) {
  ExperimentConfig config = configOf(kMonotone, {6, 7});
  const std::vector<RunRecord> runs{
      run(kMonotone, 6, 1, "CIRS", true, true, 1.0), run(kMonotone, 6, 2, "CIRS", true, true, 3.0),
      run(kMonotone, 6, 3, "CIRS", true, false, 60.0), run(kMonotone, 6, 1, "mRS", true, true, 2.0)};
  const std::string md = summaryMarkdown(runs, config);
  // A failed run counts against the success rate, not in the time.
  EXPECT_TRUE(contains(md, "| 6 | 3 | 2.00 (2.00) / 66.67% | 2.00 (2.00) / 100.00% |"));
  EXPECT_EQ(md.find("| 7 |"), std::string::npos) << "a row for an object count without runs";
}

TEST(Experiment, SummaryGivesMeanExecutionSecondsPerObjectCount) {
  ExperimentConfig config = configOf(kMonotone, {6, 7, 8});
  std::vector<RunRecord> runs{
      run(kMonotone, 6, 1, "CIRS", true, true, 1.0),   run(kMonotone, 6, 2, "CIRS", true, true, 1.0),
      run(kMonotone, 6, 3, "CIRS", true, false, 60.0), run(kMonotone, 7, 1, "CIRS", true, true, 1.0),
      run(kMonotone, 6, 1, "mRS", true, true, 2.0),    run(kMonotone, 7, 1, "mRS", true, false, 60.0)};
  const double execution[] = {40.0, 50.0, 0.0, 70.0, 41.0, 0.0};
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].stats.execution_seconds = execution[i];
  const std::string md = summaryMarkdown(runs, config);
  // Solved runs only; a method without a solved run shows none; no entry for a count without runs.
  EXPECT_TRUE(contains(md, "of the solved plans, per object count: 6: CIRS 45.00, mRS 41.00; 7: CIRS 70.00, mRS –;\n"));
}

TEST(Experiment, AblationSpeedUpOverRunsSolvedBothWaysAndItsBound) {
  ExperimentConfig config = configOf(kAblation, {7});
  config.time_limit = 40.0;
  const std::vector<RunRecord> runs{
      run(kAblation, 7, 1, "CIRS", true, true, 1.0), run(kAblation, 7, 1, "CIRS", false, true, 4.0),
      run(kAblation, 7, 2, "CIRS", true, true, 1.0), run(kAblation, 7, 2, "CIRS", false, false, 40.0),
      run(kAblation, 7, 1, "mRS", true, true, 2.0),  run(kAblation, 7, 1, "mRS", false, false, 40.0)};
  const std::string md = summaryMarkdown(runs, config);
  // Solved both ways: 1 - 1/4. Counting the unfinished run at the limit: 1 - 2/44.
  EXPECT_TRUE(contains(md, "CIRS: 75.00% over 1 run solved both ways; at least 95.45% over the 2 runs"));
  // A cell without a solved run shows no time; without a pair only the bound is given (1 - 2/40).
  EXPECT_TRUE(contains(md, "| 1.00 (1.00) / 100.00% | – / 0.00% | 2.00 (2.00) / 100.00% |"));
  EXPECT_TRUE(contains(md, "mRS: no run solved both ways; at least 95.00% over the 1 run solved"));
}

TEST(Experiment, NonMonotoneSummaryReportsBuffers) {
  ExperimentConfig config = configOf(kNonMonotone, {9});
  const std::vector<RunRecord> runs{run(kNonMonotone, 9, 1, "PERTS(CIRS)", true, true, 2.0, 1, 1, 1),
                                    run(kNonMonotone, 9, 2, "PERTS(CIRS)", true, true, 4.0, 2, 0, 1, 2),
                                    run(kNonMonotone, 9, 3, "PERTS(CIRS)", true, false, 360.0, 0, 0, 2),
                                    run(kNonMonotone, 9, 1, "PERTS(mRS)", true, false, 360.0)};
  const std::string md = summaryMarkdown(runs, config);
  // The lower bound is averaged over the same solved runs as the buffers.
  EXPECT_TRUE(contains(md, "| 9 | 3 | 3.00 (3.00) / 66.67% | – / 0.00% | 1.50 (≥ 1.00) | – |"));
  EXPECT_TRUE(contains(md, "removed from PERTS's first plan (solved runs): PERTS(CIRS) 0.50;"));
  EXPECT_TRUE(contains(md, "as the grasp relaxation allows (its bound, averaged): PERTS(CIRS) 1 of 2 (1.00);"));
  EXPECT_TRUE(contains(md, "found no plan; averaged): PERTS(CIRS) 1 of 2 (1.00);"));
  // The grasp model ruled out one buffer on the second run: both plans are as short as it allows.
  EXPECT_TRUE(contains(md, "failed left out; averaged): PERTS(CIRS) 2 of 2 (1.50);"));
  EXPECT_TRUE(contains(md, "(the grasp model's thorough moves did): PERTS(CIRS) 0 of 2; PERTS(mRS) 0 of 0;"));
}

// A plan without buffers where the roadmap's monotone search failed (its bound 1, the
// relaxation's 0) is counted as such, and as at or below both bounds.
TEST(Experiment, NonMonotoneSummaryCountsPlansWithoutBuffersBeyondTheRoadmap) {
  ExperimentConfig config = configOf(kNonMonotone, {9});
  RunRecord free = run(kNonMonotone, 9, 1, "PERTS(CIRS)", true, true, 2.0, 0, 0, 0, 0);
  free.stats.buffer_lower_bound = 1;
  const std::vector<RunRecord> runs{free, run(kNonMonotone, 9, 2, "PERTS(CIRS)", true, true, 4.0, 1, 0, 1, 1)};
  const std::string md = summaryMarkdown(runs, config);
  EXPECT_TRUE(contains(md, "(the grasp model's thorough moves did): PERTS(CIRS) 1 of 2;"));
  EXPECT_TRUE(contains(md, "as the grasp relaxation allows (its bound, averaged): PERTS(CIRS) 2 of 2 (0.50);"));
  EXPECT_TRUE(contains(md, "found no plan; averaged): PERTS(CIRS) 2 of 2 (1.00);"));
}

// Per object count, a solved plan counts as proven optimal where its buffers reach the proven
// bound; a run without the bound, or not solved, is left out.
TEST(Experiment, NonMonotoneSummaryCountsPlansProvenOptimalPerObjectCount) {
  ExperimentConfig config = configOf(kNonMonotone, {8, 9});
  std::vector<RunRecord> runs{run(kNonMonotone, 8, 1, "PERTS(CIRS)", true, true, 2.0, 1, 0, 1),
                              run(kNonMonotone, 8, 2, "PERTS(CIRS)", true, true, 2.0, 2, 0, 1),
                              run(kNonMonotone, 9, 1, "PERTS(CIRS)", true, true, 2.0, 2, 0, 1),
                              run(kNonMonotone, 9, 2, "PERTS(CIRS)", true, true, 2.0, 2, 0, 1),
                              run(kNonMonotone, 9, 3, "PERTS(CIRS)", true, false, 360.0, 0, 0, 1)};
  const int proven[] = {1, 2, 1, -1, 1};
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].stats.proven_buffer_bound = proven[i];
  runs[2].stats.buffer_lower_bound = 2;  // the roadmap's bound proves what the grasps do not
  const std::string md = summaryMarkdown(runs, config);
  EXPECT_TRUE(contains(md, "with fewer buffers exists), per object count: PERTS(CIRS) 8: 2 of 2, 9: 0 of 1;")) << md;
  EXPECT_TRUE(contains(md, "where larger), per object count: PERTS(CIRS) 8: 2 of 2, 9: 1 of 1;")) << md;
}

TEST(Experiment, NonMonotoneBuffersWithoutABoundOnEveryRunShowNoBound) {
  ExperimentConfig config = configOf(kNonMonotone, {9});
  const std::vector<RunRecord> runs{run(kNonMonotone, 9, 1, "PERTS(CIRS)", true, true, 2.0, 1, 0, 1),
                                    run(kNonMonotone, 9, 2, "PERTS(CIRS)", true, true, 4.0, 2, 0, -1)};
  const std::string md = summaryMarkdown(runs, config);
  EXPECT_TRUE(contains(md, "/ 100.00% | 1.50 |"));
}

TEST(Experiment, CsvHasOneRowPerRunUnderItsHeader) {
  const std::string path = testing::TempDir() + "experiment_results.csv";
  RunRecord r = run(kNonMonotone, 9, 4, "PERTS(CIRS)", true, true, 2.5, 1, 2, 1, 1);
  r.stats.execution_seconds = 61.25;
  r.stats.max_held_tilt_deg = 3.5;
  r.stats.min_held_clearance_mm = 8.25;
  writeCsv({r}, path);
  std::ifstream in(path);
  std::string header, row, extra;
  ASSERT_TRUE(std::getline(in, header));
  ASSERT_TRUE(std::getline(in, row));
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header,
            "experiment,objects,seed,method,labeled,solved,validated,seconds,execution_seconds,max_held_tilt_deg,"
            "min_held_clearance_mm,actions,buffers,buffers_dropped,"
            "relaxation_buffer_bound,relaxation_bound_exact,buffer_lower_bound,model_buffer_bound,proven_buffer_bound,"
            "proof_seconds,motion_queries,moves_tried,sampling_queries,sampling_solved");
  EXPECT_EQ(row, "nonmonotone,9,4,PERTS(CIRS),1,1,1,2.5,61.25,3.5,8.25,10,1,2,1,-1,1,1,-1,0,0,0,0,0");
  std::remove(path.c_str());
}

TEST(Experiment, SoakSummaryCountsOutcomesAndOverrunsOfTheLimit) {
  std::vector<RunRecord> runs;
  for (int i = 0; i < 97; ++i) runs.push_back(run(kSoak, 8, 100000 + i, "PERTS(CIRS)", true, true, 0.5));
  runs.push_back(run(kSoak, 9, 200000, "PERTS(CIRS)", true, false, 2.01));  // at the limit, unsolved
  runs.push_back(run(kSoak, 9, 200001, "PERTS(CIRS)", true, false, 2.2));   // 0.2 s over, but found a plan...
  runs.back().status = PlanStatus::Invalid;                                 // ...the validator rejected
  runs.push_back(run(kSoak, 10, 200002, "PERTS(CIRS)", true, false, 0.1));
  runs.back().status = PlanStatus::BlockedInEveryOrder;
  runs.push_back(run(kSoak, 11, 200003, "bogus", true, false, 0.0));
  runs.back().status = PlanStatus::Error;
  runs.back().error = "boom";
  runs[3].peak_rss_mb = 250.0;
  const SoakSummary s = summarizeSoak(runs, 2.0);
  EXPECT_EQ(s.runs, 101);
  EXPECT_EQ(s.solved, 97);
  EXPECT_EQ(s.invalid, 1);
  EXPECT_EQ(s.crashes, 1);
  EXPECT_EQ(s.unsolved, 2);
  EXPECT_EQ(s.unsolvable, 1);
  EXPECT_EQ(s.hit_limit, 2);
  EXPECT_NEAR(s.worst_overrun, 0.2, 1e-9);
  // 100 runs that did not crash: the 99th percentile is the second largest overrun.
  EXPECT_NEAR(s.p99_overrun, 0.01, 1e-9);
  EXPECT_NEAR(s.worst_seconds_at_limit, 2.2, 1e-9);
  EXPECT_EQ(s.peak_rss_mb, 250.0);
  ASSERT_EQ(s.crash_messages.size(), 1u);
  EXPECT_EQ(s.crash_messages[0], "11 objects seed 200003: boom");
}

TEST(Experiment, SoakDrawsDistinctInstancesFromItsSeedOutsideTheProtocolsSeeds) {
  ExperimentConfig config = configOf(kSoak, {6, 7, 8, 9, 10, 11, 12});
  config.instances = 50;
  config.seed = 7;
  const auto a = soakInstances(config), b = soakInstances(config);
  ASSERT_EQ(a.size(), 50u);
  std::set<std::pair<int, unsigned>> distinct;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].objects, b[i].objects);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_GE(a[i].objects, 6);
    EXPECT_LE(a[i].objects, 12);
    EXPECT_GE(a[i].seed, kSoakFirstSeed);
    EXPECT_LE(a[i].seed, kSoakLastSeed);
    distinct.insert({a[i].objects, a[i].seed});
  }
  EXPECT_EQ(distinct.size(), a.size());
  config.seed = 8;
  EXPECT_NE(soakInstances(config)[0].seed, a[0].seed);
}

namespace {

ExperimentConfig tinySoak(std::vector<std::string> methods) {
  ExperimentConfig config = configOf(kSoak, {6, 7, 8});
  config.instances = methods.size() > 1 ? 2 : 4;
  // A budget no run nears: these tests check validation and crash handling, never speed. Seed 5
  // draws four instances that plan in 0.5-2 s each in the Release build, so the tests stay short
  // under the sanitizers too.
  config.time_limit = 60.0;
  config.jobs = 2;
  config.seed = 5;
  config.methods = std::move(methods);
  return config;
}

}  // namespace

TEST(Experiment, SoakOnTheSmallRoadmapValidatesEveryPlanWithoutCrashes) {
  const ExperimentConfig config = tinySoak({"CIRS"});
  const auto records =
      runExperiment(test::smallConfig(), test::robot(), test::smallRoadmap(), config, soakInstances(config), {});
  ASSERT_EQ(records.size(), 4u);
  for (const RunRecord& r : records) {
    EXPECT_EQ(r.method, "PERTS(CIRS)");
    EXPECT_NE(r.status, PlanStatus::Invalid) << r.objects << " objects seed " << r.seed;
    EXPECT_NE(r.status, PlanStatus::Error) << r.objects << " objects seed " << r.seed << ": " << r.error;
  }
  const SoakSummary s = summarizeSoak(records, config.time_limit);
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.solved + s.invalid + s.crashes + s.unsolved, s.runs);
  EXPECT_EQ(s.invalid, 0);
  EXPECT_EQ(s.crashes, 0);
  EXPECT_GT(s.solved, 0);
  EXPECT_GT(s.peak_rss_mb, 0.0);
  const std::string md = summaryMarkdown(records, config);
  EXPECT_TRUE(contains(md, "| 4 | " + std::to_string(s.solved) + " | 0 | 0 |"));
}

TEST(Experiment, SoakCountsAnExceptionInARunAsACrashAndGoesOn) {
  // The planner throws for a method it does not know: from inside the run, as any failure would.
  const ExperimentConfig config = tinySoak({"NoSuchSolver", "CIRS"});
  const auto records =
      runExperiment(test::smallConfig(), test::robot(), test::smallRoadmap(), config, soakInstances(config), {});
  ASSERT_EQ(records.size(), 4u);
  int crashed = 0;
  for (const RunRecord& r : records) {
    const bool crash = r.status == PlanStatus::Error;
    crashed += crash;
    EXPECT_EQ(crash, r.method == "NoSuchSolver");
    if (crash) {
      EXPECT_NE(r.error.find("unknown method 'NoSuchSolver'"), std::string::npos) << r.error;
    }
  }
  EXPECT_EQ(crashed, 2);
  const SoakSummary s = summarizeSoak(records, config.time_limit);
  EXPECT_EQ(s.crashes, 2);
  EXPECT_EQ(s.solved + s.invalid + s.crashes + s.unsolved, 4);
  EXPECT_EQ(s.invalid, 0);
  ASSERT_EQ(s.crash_messages.size(), 2u);
  EXPECT_NE(summaryMarkdown(records, config).find("Crashes:\n- "), std::string::npos);
  const std::string path = testing::TempDir() + "soak_results.csv";
  writeSoakCsv(records, config.time_limit, path);
  std::ifstream in(path);
  std::string line;
  int rows = 0, crash_rows = 0;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("objects,seed,method,solved,found,validated,unsolvable,crashed,", 0), 0u) << line;
  while (std::getline(in, line)) {
    ++rows;
    crash_rows += line.find("NoSuchSolver") != std::string::npos && line.find("\"") != std::string::npos;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(crash_rows, 2);
  std::remove(path.c_str());
}

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A non-monotone experiment of 3 instances x 2 methods, each run with its own figures.
ExperimentRecord shardableExperiment() {
  ExperimentRecord e;
  e.config = configOf(kNonMonotone, {9, 10});
  e.config.methods = {"CIRS", "mRS"};
  e.instances = {{9, 2}, {9, 7}, {10, 3}};
  e.counts[9] = {8, 6, 2, 0, 0};
  e.counts[10] = {4, 3, 1, 0, 0};
  return e;
}

std::vector<RunRecord> runsOf(const ExperimentRecord& e) {
  std::vector<RunRecord> runs;
  int k = 0;
  for (const ExperimentJob& j : experimentJobs(e.config, e.instances)) {
    ++k;
    RunRecord r = run(kNonMonotone, j.instance.objects, j.instance.seed, "PERTS(" + j.method + ")", j.labeled, k != 4,
                      0.25 * k, k % 3, k % 2, 1, 1 + k % 2);
    r.stats.motion.motion_queries = 100 + k;
    r.stats.moves_tried = 1000 + k;
    runs.push_back(r);
  }
  return runs;
}

// Writes slice `shard` of `shards` of e's runs into a folder of its own, as `--shard` does.
std::string writeSlice(ExperimentRecord e, const std::vector<RunRecord>& all, int shard, int shards) {
  e.config.shard = shard;
  e.config.shards = shards;
  std::vector<RunRecord> mine;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (inShard(e.config, i)) mine.push_back(all[i]);
  const std::string folder = test::tempPath("slice_" + std::to_string(shard) + "_of_" + std::to_string(shards));
  std::filesystem::create_directories(folder);
  writeCsv(mine, folder + "/results.csv");
  writeExperimentFile(e, folder + "/experiment.yaml");
  return folder;
}

}  // namespace

TEST(Experiment, MergedSlicesGiveTheUnshardedCsvAndSummary) {
  const ExperimentRecord e = shardableExperiment();
  const std::vector<RunRecord> all = runsOf(e);
  const std::string whole = test::tempPath("unsharded.csv");
  writeCsv(all, whole);
  for (int shards : {1, 2, 4, 7}) {
    std::vector<std::string> folders;
    for (int k = shards; k >= 1; --k) folders.push_back(writeSlice(e, all, k, shards));  // any order
    const MergedExperiment m = mergeShards(folders);
    const std::string merged = test::tempPath("merged_" + std::to_string(shards) + ".csv");
    writeCsv(m.records, merged);
    EXPECT_EQ(readFile(merged), readFile(whole)) << shards << " slices";
    EXPECT_EQ(summaryMarkdown(m.records, m.record.config, m.record.counts), summaryMarkdown(all, e.config, e.counts))
        << shards << " slices";
    EXPECT_EQ(m.record.config.shards, 1);
  }
}

TEST(Experiment, ExperimentFileReadsBackWhatWasWritten) {
  ExperimentRecord e = shardableExperiment();
  e.config.shard = 2;
  e.config.shards = 3;
  const std::string path = test::tempPath("experiment.yaml");
  writeExperimentFile(e, path);
  const ExperimentRecord back = readExperimentFile(path);
  const std::string again = test::tempPath("experiment_again.yaml");
  writeExperimentFile(back, again);
  EXPECT_EQ(readFile(again), readFile(path));
  EXPECT_EQ(back.config.shard, 2);
  EXPECT_EQ(back.config.shards, 3);
  ASSERT_EQ(back.instances.size(), 3u);
  EXPECT_EQ(back.instances[2].seed, 3u);
  EXPECT_EQ(back.counts.at(10).nonmonotone, 1);
}

// Each refusal names the file at fault.
TEST(Experiment, MergeRefusesMissingRepeatedOrForeignSlices) {
  const ExperimentRecord e = shardableExperiment();
  const std::vector<RunRecord> all = runsOf(e);
  const std::string one = writeSlice(e, all, 1, 3), two = writeSlice(e, all, 2, 3), three = writeSlice(e, all, 3, 3);
  const auto refusal = [](const std::vector<std::string>& folders) -> std::string {
    try {
      mergeShards(folders);
    } catch (const InputError& err) {
      return err.what();
    }
    return "";
  };
  EXPECT_NE(refusal({one, three}).find("slice 2 of 3 is missing"), std::string::npos);
  EXPECT_NE(refusal({one, two, two, three}).find("slice 2 given twice"), std::string::npos);
  ExperimentRecord other = e;
  other.config.time_limit = 100;
  other.config.shard = 2;
  other.config.shards = 3;
  writeExperimentFile(other, two + "/experiment.yaml");
  EXPECT_NE(refusal({one, two, three}).find(two + "/experiment.yaml: run with other settings"), std::string::npos);
  other = e;
  other.instances[1].seed = 8;
  other.config.shard = 2;
  other.config.shards = 3;
  writeExperimentFile(other, two + "/experiment.yaml");
  EXPECT_NE(refusal({one, two, three}).find("other instances"), std::string::npos);
  writeSlice(e, all, 2, 3);
  std::ofstream(three + "/results.csv", std::ios::app) << "nonmonotone,9,2,PERTS(CIRS),1,1,1\n";
  EXPECT_NE(refusal({one, two, three}).find(three + "/results.csv: row"), std::string::npos);
}

// The real thing: `rearrange bench --shard I/N` slices run by GNU parallel, joined by
// `rearrange bench merge`, give the unsharded run's results.csv (the planning seconds aside).
TEST(Experiment, ShardedUnderGnuParallelMergesToTheUnshardedRun) {
  if (std::system("parallel --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  test::smallRoadmap();  // its cache serves the command-line runs
  const std::string base = std::string("'") + REARRANGE_BIN +
                           "' bench --experiment monotone --objects 6 --instances 1 --methods CIRS,DFSDP --jobs 1 "
                           "--time-limit 60 --classify-time-limit 30 --nodes " +
                           std::to_string(test::kSmallRoadmapNodes) + " --cache '" + test::smallRoadmapCachePath() +
                           "' --json";
  const std::string dir = test::tempPath("sharded");
  ASSERT_EQ(std::system((base + " --out '" + dir + "/whole' > /dev/null").c_str()), 0);
  ASSERT_EQ(std::system(("parallel --halt now,fail=1 " + base + " --shard {}/2 --out '" + dir +
                         "/slice{}' '>' /dev/null ::: 1 2")
                            .c_str()),
            0);
  ASSERT_EQ(std::system(("'" + std::string(REARRANGE_BIN) + "' bench merge '" + dir + "/slice1' '" + dir +
                         "/slice2' --out '" + dir + "/merged' --json > /dev/null")
                            .c_str()),
            0);
  std::vector<RunRecord> whole = readCsv(dir + "/whole/results.csv"), merged = readCsv(dir + "/merged/results.csv");
  ASSERT_EQ(whole.size(), 2u);  // one instance, two methods: a run per slice
  for (std::vector<RunRecord>* runs : {&whole, &merged})
    for (RunRecord& r : *runs) r.stats.planning_seconds = 0;  // the one figure that varies
  const std::string a = test::tempPath("whole.csv"), b = test::tempPath("merged.csv");
  writeCsv(whole, a);
  writeCsv(merged, b);
  EXPECT_EQ(readFile(b), readFile(a));
  EXPECT_EQ(readFile(dir + "/merged/experiment.yaml"), readFile(dir + "/whole/experiment.yaml"));
}
