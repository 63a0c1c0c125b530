// The hooks a front end plans through: a deadline that also watches a cancel flag, and the
// progress reporter that forwards stages and counters.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "shelf_rearrangement/task/plan_progress.h"
#include "shelf_rearrangement/util/deadline.h"

using namespace shelf;

TEST(Deadline, ExpiresWhenItsCancelFlagIsRaised) {
  std::atomic<bool> cancel{false};
  const Deadline far = Deadline::in(3600.0).cancelledBy(&cancel);
  const Deadline endless = Deadline::never().cancelledBy(&cancel);
  EXPECT_FALSE(far.expired());
  EXPECT_FALSE(endless.expired());
  EXPECT_FALSE(far.cancelled());
  EXPECT_GT(far.remaining(), 3000.0);
  cancel = true;
  EXPECT_TRUE(far.expired());
  EXPECT_TRUE(endless.expired());
  EXPECT_TRUE(far.cancelled());
  EXPECT_EQ(far.remaining(), 0.0);
  // Without a flag nothing changes: a past deadline is expired, not cancelled.
  const Deadline past = Deadline::in(0.0).cancelledBy(nullptr);
  EXPECT_TRUE(past.expired());
  EXPECT_FALSE(past.cancelled());
  EXPECT_FALSE(Deadline::never().expired());
}

TEST(ProgressReporter, ForwardsEveryChangeWithTheCountersSoFar) {
  std::vector<PlanProgress> seen;
  ProgressReporter progress([&seen](const PlanProgress& p) { seen.push_back(p); });
  progress.stage(PlanStage::MonotoneSearch);
  progress.moveTried();
  progress.moveTried();
  progress.stage(PlanStage::Perturbations);
  progress.movesTried(10);  // the search's own count replaces the running one
  progress.bestBuffers(2);
  progress.stage(PlanStage::Validating);
  ASSERT_EQ(seen.size(), 7u);
  EXPECT_EQ(seen[0].stage, PlanStage::MonotoneSearch);
  EXPECT_EQ(seen[0].moves_tried, 0);
  EXPECT_EQ(seen[0].best_buffers, -1);
  EXPECT_EQ(seen[2].moves_tried, 2);
  EXPECT_EQ(seen[3].stage, PlanStage::Perturbations);
  EXPECT_EQ(seen[4].moves_tried, 10);
  EXPECT_EQ(seen[5].best_buffers, 2);
  EXPECT_EQ(seen[6].stage, PlanStage::Validating);
  EXPECT_EQ(seen[6].moves_tried, 10);
  EXPECT_STREQ(planStageName(PlanStage::LoadingRoadmap), "roadmap loading");
  EXPECT_STREQ(planStageName(PlanStage::Improving), "improving");
}

TEST(ProgressReporter, WithoutACallbackItOnlyCounts) {
  ProgressReporter progress;
  progress.moveTried();
  progress.bestBuffers(1);
  EXPECT_EQ(progress.now().moves_tried, 1);
  EXPECT_EQ(progress.now().best_buffers, 1);
}
