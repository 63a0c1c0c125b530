// Tests of what every report of a plan is made from: its status, and the one list of figures
// behind the JSON line of `rearrange plan` and the experiment's results.csv. The names are read
// by src/tools/plot_results.py, test/packaging/check_packaging.py and people's scripts: they are
// pinned here.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "shelf_rearrangement/bench/experiment.h"

using namespace shelf;

namespace {

// A plan whose every figure differs from every other, so a key that shows another's value shows.
PlanResult distinctFigures() {
  PlanResult r;
  r.status = PlanStatus::Solved;
  r.message = "solved";
  r.method = "PERTS(CIRS)";
  r.objects = 9;
  PlanStatistics& s = r.stats;
  s.actions = 11;
  s.buffers = 2;
  s.buffers_dropped = 3;
  s.relaxation_buffer_bound = 0;
  s.relaxation_bound_exact = -1;  // 0 and 1 are other figures'
  s.buffer_lower_bound = 1;
  s.first_plan_buffers = 5;
  s.model_plan_buffers = 4;
  s.model_conflicts = 6;
  s.model_buffer_bound = 7;
  s.proven_buffer_bound = 8;
  s.proof_seconds = 0.625;
  s.moves_tried = 81;
  s.pruned_moves = 82;
  s.planning_seconds = 1.5;
  s.validation_seconds = 0.125;
  s.execution_seconds = 60.25;
  s.max_held_tilt_deg = 2.5;
  s.min_held_clearance_mm = 7.75;
  s.motion.motion_queries = 44;
  s.motion.collision_checks = 83;
  s.motion.sampling_queries = 84;
  s.motion.sampling_solved = 85;
  s.motion.moves_planned = 86;  // not reported
  r.order = {3, 1, 2};
  return r;
}

// key -> value as text, in the order visited.
std::vector<std::pair<std::string, std::string>> jsonFields(const PlanResult& r, bool labeled, bool from_cache) {
  PlanRequest request;
  request.labeled = labeled;
  RoadmapBuildInfo roadmap;
  roadmap.loaded_from_cache = from_cache;
  roadmap.seconds = 0.375;
  std::vector<std::pair<std::string, std::string>> out;
  forEachPlanField(r, request, roadmap, [&](const char* key, const auto& value) {
    std::ostringstream text;
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::vector<int>>) {
      for (int v : value) text << v << ' ';
    } else {
      text << std::boolalpha << value;
    }
    out.emplace_back(key, text.str());
  });
  return out;
}

}  // namespace

TEST(Outcome, JsonLineHasItsKeysInOrder) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : jsonFields(PlanResult(), true, false)) keys.push_back(key);
  const std::vector<std::string> expected{"solved",
                                          "validated",
                                          "unsolvable",
                                          "message",
                                          "method",
                                          "labeled",
                                          "objects",
                                          "planning_seconds",
                                          "validation_seconds",
                                          "execution_seconds",
                                          "max_held_tilt_deg",
                                          "min_held_clearance_mm",
                                          "actions",
                                          "buffers",
                                          "buffers_dropped",
                                          "relaxation_buffer_bound",
                                          "relaxation_bound_exact",
                                          "buffer_lower_bound",
                                          "first_plan_buffers",
                                          "model_plan_buffers",
                                          "model_conflicts",
                                          "model_buffer_bound",
                                          "proven_buffer_bound",
                                          "proof_seconds",
                                          "motion_queries",
                                          "motion_queries_per_action",
                                          "collision_checks",
                                          "moves_tried",
                                          "pruned_moves",
                                          "sampling_queries",
                                          "sampling_solved",
                                          "ordering",
                                          "roadmap_loaded_from_cache",
                                          "roadmap_seconds"};
  EXPECT_EQ(keys, expected);
}

TEST(Outcome, JsonLineKeysShowTheirOwnFigures) {
  std::map<std::string, std::string> fields;
  for (const auto& [key, value] : jsonFields(distinctFigures(), false, true)) fields[key] = value;
  const std::map<std::string, std::string> expected{{"solved", "true"},
                                                    {"validated", "true"},
                                                    {"unsolvable", "false"},
                                                    {"message", "solved"},
                                                    {"method", "PERTS(CIRS)"},
                                                    {"labeled", "false"},
                                                    {"objects", "9"},
                                                    {"planning_seconds", "1.5"},
                                                    {"validation_seconds", "0.125"},
                                                    {"execution_seconds", "60.25"},
                                                    {"max_held_tilt_deg", "2.5"},
                                                    {"min_held_clearance_mm", "7.75"},
                                                    {"actions", "11"},
                                                    {"buffers", "2"},
                                                    {"buffers_dropped", "3"},
                                                    {"relaxation_buffer_bound", "0"},
                                                    {"relaxation_bound_exact", "-1"},
                                                    {"buffer_lower_bound", "1"},
                                                    {"first_plan_buffers", "5"},
                                                    {"model_plan_buffers", "4"},
                                                    {"model_conflicts", "6"},
                                                    {"model_buffer_bound", "7"},
                                                    {"proven_buffer_bound", "8"},
                                                    {"proof_seconds", "0.625"},
                                                    {"motion_queries", "44"},
                                                    {"motion_queries_per_action", "4"},
                                                    {"collision_checks", "83"},
                                                    {"moves_tried", "81"},
                                                    {"pruned_moves", "82"},
                                                    {"sampling_queries", "84"},
                                                    {"sampling_solved", "85"},
                                                    {"ordering", "3 1 2 "},
                                                    {"roadmap_loaded_from_cache", "true"},
                                                    {"roadmap_seconds", "0.375"}};
  EXPECT_EQ(fields, expected);
}

TEST(Outcome, CsvHeaderAndRowComeFromTheSameFigures) {
  RunRecord run;
  run.experiment = ExperimentKind::NonMonotone;
  run.objects = 9;
  run.seed = 4;
  run.method = "PERTS(CIRS)";
  run.status = PlanStatus::Solved;
  run.stats = distinctFigures().stats;
  const std::string path = testing::TempDir() + "outcome_results.csv";
  writeCsv({run}, path);
  std::ifstream in(path);
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header));
  ASSERT_TRUE(std::getline(in, row));
  EXPECT_EQ(header,
            "experiment,objects,seed,method,labeled,solved,validated,seconds,execution_seconds,max_held_tilt_deg,"
            "min_held_clearance_mm,actions,buffers,buffers_dropped,relaxation_buffer_bound,relaxation_bound_exact,"
            "buffer_lower_bound,model_buffer_bound,proven_buffer_bound,proof_seconds,motion_queries,moves_tried,"
            "sampling_queries,sampling_solved");
  EXPECT_EQ(row, "nonmonotone,9,4,PERTS(CIRS),1,1,1,1.5,60.25,2.5,7.75,11,2,3,0,-1,1,7,8,0.625,44,81,84,85");
  std::remove(path.c_str());
}

TEST(Outcome, FoundAndUnsolvableFollowTheStatus) {
  for (PlanStatus s : {PlanStatus::Solved, PlanStatus::Invalid}) EXPECT_TRUE(planFound(s));
  for (PlanStatus s :
       {PlanStatus::TimeLimit, PlanStatus::NoMonotonePlan, PlanStatus::SearchExhausted, PlanStatus::NoGraspAtStart,
        PlanStatus::NoGraspAtGoal, PlanStatus::BlockedInEveryOrder, PlanStatus::Error})
    EXPECT_FALSE(planFound(s));
  for (PlanStatus s : {PlanStatus::NoGraspAtStart, PlanStatus::NoGraspAtGoal, PlanStatus::BlockedInEveryOrder})
    EXPECT_TRUE(provedUnsolvable(s));
  for (PlanStatus s : {PlanStatus::Solved, PlanStatus::Invalid, PlanStatus::TimeLimit, PlanStatus::NoMonotonePlan,
                       PlanStatus::SearchExhausted, PlanStatus::Error})
    EXPECT_FALSE(provedUnsolvable(s));
}

// The classification reads the status, whatever the message says.
TEST(Outcome, SeedVerdictFollowsTheMonotoneSolvesStatus) {
  const std::vector<std::pair<PlanStatus, SeedVerdict>> cases{{PlanStatus::Solved, SeedVerdict::Monotone},
                                                              {PlanStatus::NoMonotonePlan, SeedVerdict::NonMonotone},
                                                              {PlanStatus::NoGraspAtStart, SeedVerdict::Ungraspable},
                                                              {PlanStatus::NoGraspAtGoal, SeedVerdict::Ungraspable},
                                                              {PlanStatus::TimeLimit, SeedVerdict::Undecided},
                                                              {PlanStatus::Invalid, SeedVerdict::Undecided}};
  for (const auto& [status, verdict] : cases) {
    PlanResult r;
    r.status = status;
    r.message = "no monotone solution";
    EXPECT_EQ(classifySeed(r), verdict) << static_cast<int>(status);
  }
}

TEST(Outcome, ExperimentKindsGoByTheirNames) {
  for (ExperimentKind k :
       {ExperimentKind::Ablation, ExperimentKind::Monotone, ExperimentKind::NonMonotone, ExperimentKind::Soak})
    EXPECT_EQ(experimentNamed(experimentName(k)), k);
  EXPECT_STREQ(experimentName(ExperimentKind::NonMonotone), "nonmonotone");
  EXPECT_FALSE(experimentNamed("non-monotone"));
  EXPECT_FALSE(experimentNamed(""));
}
