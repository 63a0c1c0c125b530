// Tests of the experiment report: the tables and figures `rearrange bench` writes from its runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "shelf_rearrangement/bench/experiment.h"

using namespace shelf;

namespace {

RunRecord run(const std::string& kind, int objects, unsigned seed, const std::string& method, bool labeled,
              bool solved, double seconds, int buffers = 0, int dropped = 0, int bound = -1, int model_bound = -1) {
  RunRecord r;
  r.experiment = kind;
  r.objects = objects;
  r.seed = seed;
  r.method = method;
  r.labeled = labeled;
  r.solved = r.validated = solved;
  r.seconds = seconds;
  r.actions = solved ? objects + buffers : 0;
  r.buffers = buffers;
  r.buffers_dropped = dropped;
  r.buffer_lower_bound = bound;
  r.model_buffer_bound = model_bound;
  return r;
}

}  // namespace

TEST(Experiment, SummaryGivesMeanMedianAndSuccessOfSolvedRuns) {
  ExperimentConfig config;
  config.kind = "monotone";
  config.objects = {6, 7};
  const std::vector<RunRecord> runs{run("monotone", 6, 1, "CIRS", true, true, 1.0),
                                    run("monotone", 6, 2, "CIRS", true, true, 3.0),
                                    run("monotone", 6, 3, "CIRS", true, false, 60.0),
                                    run("monotone", 6, 1, "mRS", true, true, 2.0)};
  const std::string md = summaryMarkdown(runs, config);
  // A failed run counts against the success rate, not in the time.
  EXPECT_NE(md.find("| 6 | 3 | 2.00 (2.00) / 66.67% | 2.00 (2.00) / 100.00% |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| 7 |"), std::string::npos) << "a row for an object count without runs";
}

TEST(Experiment, SummaryGivesMeanExecutionSecondsPerObjectCount) {
  ExperimentConfig config;
  config.kind = "monotone";
  config.objects = {6, 7, 8};
  std::vector<RunRecord> runs{run("monotone", 6, 1, "CIRS", true, true, 1.0),
                              run("monotone", 6, 2, "CIRS", true, true, 1.0),
                              run("monotone", 6, 3, "CIRS", true, false, 60.0),
                              run("monotone", 7, 1, "CIRS", true, true, 1.0),
                              run("monotone", 6, 1, "mRS", true, true, 2.0),
                              run("monotone", 7, 1, "mRS", true, false, 60.0)};
  const double execution[] = {40.0, 50.0, 0.0, 70.0, 41.0, 0.0};
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].execution_seconds = execution[i];
  const std::string md = summaryMarkdown(runs, config);
  // Solved runs only; a method without a solved run shows none; no entry for a count without runs.
  EXPECT_NE(md.find("of the solved plans, per object count: 6: CIRS 45.00, mRS 41.00; 7: CIRS 70.00, mRS –;\n"),
            std::string::npos)
      << md;
}

TEST(Experiment, AblationSpeedUpOverRunsSolvedBothWaysAndItsBound) {
  ExperimentConfig config;
  config.kind = "ablation";
  config.objects = {7};
  config.time_limit = 40.0;
  const std::vector<RunRecord> runs{run("ablation", 7, 1, "CIRS", true, true, 1.0),
                                    run("ablation", 7, 1, "CIRS", false, true, 4.0),
                                    run("ablation", 7, 2, "CIRS", true, true, 1.0),
                                    run("ablation", 7, 2, "CIRS", false, false, 40.0),
                                    run("ablation", 7, 1, "mRS", true, true, 2.0),
                                    run("ablation", 7, 1, "mRS", false, false, 40.0)};
  const std::string md = summaryMarkdown(runs, config);
  // Solved both ways: 1 - 1/4. Counting the unfinished run at the limit: 1 - 2/44.
  EXPECT_NE(md.find("CIRS: 75.00% over 1 run solved both ways; at least 95.45% over the 2 runs"), std::string::npos)
      << md;
  // A cell without a solved run shows no time; without a pair only the bound is given (1 - 2/40).
  EXPECT_NE(md.find("| 1.00 (1.00) / 100.00% | – / 0.00% | 2.00 (2.00) / 100.00% |"), std::string::npos) << md;
  EXPECT_NE(md.find("mRS: no run solved both ways; at least 95.00% over the 1 run solved"), std::string::npos) << md;
}

TEST(Experiment, NonMonotoneSummaryReportsBuffers) {
  ExperimentConfig config;
  config.kind = "nonmonotone";
  config.objects = {9};
  const std::vector<RunRecord> runs{run("nonmonotone", 9, 1, "PERTS(CIRS)", true, true, 2.0, 1, 1, 1),
                                    run("nonmonotone", 9, 2, "PERTS(CIRS)", true, true, 4.0, 2, 0, 1, 2),
                                    run("nonmonotone", 9, 3, "PERTS(CIRS)", true, false, 360.0, 0, 0, 2),
                                    run("nonmonotone", 9, 1, "PERTS(mRS)", true, false, 360.0)};
  const std::string md = summaryMarkdown(runs, config);
  // The lower bound is averaged over the same solved runs as the buffers.
  EXPECT_NE(md.find("| 9 | 3 | 3.00 (3.00) / 66.67% | – / 0.00% | 1.50 (≥ 1.00) | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("removed from PERTS's first plan (solved runs): PERTS(CIRS) 0.50;"), std::string::npos) << md;
  EXPECT_NE(md.find("as few buffers as the lower bound allows: PERTS(CIRS) 1 of 2; PERTS(mRS) 0 of 0;"),
            std::string::npos)
      << md;
  // The grasp model ruled out one buffer on the second run: both plans are as short as it allows.
  EXPECT_NE(md.find("the larger of the two bounds, averaged): PERTS(CIRS) 2 of 2 (1.50);"), std::string::npos) << md;
}

TEST(Experiment, NonMonotoneBuffersWithoutABoundOnEveryRunShowNoBound) {
  ExperimentConfig config;
  config.kind = "nonmonotone";
  config.objects = {9};
  const std::vector<RunRecord> runs{run("nonmonotone", 9, 1, "PERTS(CIRS)", true, true, 2.0, 1, 0, 1),
                                    run("nonmonotone", 9, 2, "PERTS(CIRS)", true, true, 4.0, 2, 0, -1)};
  const std::string md = summaryMarkdown(runs, config);
  EXPECT_NE(md.find("/ 100.00% | 1.50 |"), std::string::npos) << md;
}

TEST(Experiment, CsvHasOneRowPerRunUnderItsHeader) {
  const std::string path = testing::TempDir() + "experiment_results.csv";
  RunRecord r = run("nonmonotone", 9, 4, "PERTS(CIRS)", true, true, 2.5, 1, 2, 1, 1);
  r.execution_seconds = 61.25;
  writeCsv({r}, path);
  std::ifstream in(path);
  std::string header, row, extra;
  ASSERT_TRUE(std::getline(in, header));
  ASSERT_TRUE(std::getline(in, row));
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header,
            "experiment,objects,seed,method,labeled,solved,validated,seconds,execution_seconds,actions,buffers,"
            "buffers_dropped,"
            "buffer_lower_bound,model_buffer_bound,motion_queries,moves_tried,sampling_queries,sampling_solved");
  EXPECT_EQ(row, "nonmonotone,9,4,PERTS(CIRS),1,1,1,2.5,61.25,10,1,2,1,1,0,0,0,0");
  std::remove(path.c_str());
}
