// Integration test of planner_node's ~rearrange action against a real master: a goal planned
// with feedback while it runs, a cancelled goal that stops its search within the 0.5 s the
// action promises, and the node planning the next goal after it.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <vector>

#include "planner_client.h"
#include "shelf_rearrangement/RearrangeAction.h"

namespace {

using Client = actionlib::SimpleActionClient<shelf_rearrangement::RearrangeAction>;
using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The feedback of one goal, with when each arrived.
struct FeedbackLog {
  std::mutex m;
  std::vector<shelf_rearrangement::RearrangeFeedback> feedback;
  std::vector<Clock::time_point> arrived;
  void add(const shelf_rearrangement::RearrangeFeedbackConstPtr& f) {
    std::lock_guard<std::mutex> lock(m);
    feedback.push_back(*f);
    arrived.push_back(Clock::now());
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(m);
    return feedback.size();
  }
  long movesTried() {
    std::lock_guard<std::mutex> lock(m);
    return feedback.empty() ? 0 : feedback.back().moves_tried;
  }
};

shelf_rearrangement::RearrangeGoal drawnGoal(int objects, int seed, const std::string& method, double limit) {
  shelf_rearrangement::RearrangeGoal g;
  g.object_count = objects;
  g.seed = seed;
  g.method = method;
  g.time_limit = limit;
  return g;
}

void send(Client& client, const shelf_rearrangement::RearrangeGoal& goal, FeedbackLog& log) {
  client.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                  [&log](const shelf_rearrangement::RearrangeFeedbackConstPtr& f) { log.add(f); });
}

class RearrangeAction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(shelf_test::waitForPlannerReady(600)) << "planner_node never became ready";
    client_ = new Client("/planner_node/rearrange", false);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(60))) << "no ~rearrange action server";
  }
  static void TearDownTestSuite() {
    delete client_;
    client_ = nullptr;
  }
  static Client* client_;
};
Client* RearrangeAction::client_ = nullptr;

}  // namespace

// A goal is planned like ~plan, with feedback at least every 0.5 s while it runs.
TEST_F(RearrangeAction, GoalSolvedWithFeedbackEveryHalfSecond) {
  FeedbackLog log;
  const auto sent = Clock::now();
  send(*client_, drawnGoal(8, 1, "CIRS", 120), log);
  ASSERT_TRUE(client_->waitForResult(ros::Duration(300)));
  const auto done = Clock::now();
  ASSERT_EQ(client_->getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << client_->getState().getText();
  const auto result = client_->getResult();
  ASSERT_TRUE(result->success) << result->message;
  EXPECT_EQ(result->objects, 8);
  EXPECT_GE(result->actions, 8);
  EXPECT_EQ(result->buffers, result->actions - 8);
  EXPECT_EQ(static_cast<int>(result->order.size()), result->actions);
  EXPECT_GE(result->trajectory.points.size(), 2u);

  // The same goal through ~plan gives the same plan.
  const auto srv = shelf_test::callPlan(shelf_test::drawnRequest(8, 1, 120));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.order, result->order);

  std::lock_guard<std::mutex> lock(log.m);
  ASSERT_FALSE(log.feedback.empty()) << "no feedback at all";
  double longest_gap = secondsBetween(sent, log.arrived.front());
  for (std::size_t i = 1; i < log.arrived.size(); ++i)
    longest_gap = std::max(longest_gap, secondsBetween(log.arrived[i - 1], log.arrived[i]));
  // The last feedback may come a period before the result.
  longest_gap = std::max(longest_gap, secondsBetween(log.arrived.back(), done) - 0.5);
  std::printf("[rearrange] %zu feedback messages over %.2f s, longest gap %.3f s, last: %s, %ld moves\n",
              log.feedback.size(), secondsBetween(sent, done), longest_gap, log.feedback.back().stage.c_str(),
              static_cast<long>(log.feedback.back().moves_tried));
  EXPECT_LE(longest_gap, 0.5) << "feedback must come at least every 0.5 s";
  for (std::size_t i = 1; i < log.feedback.size(); ++i) {
    EXPECT_GE(log.feedback[i].elapsed, log.feedback[i - 1].elapsed);
    EXPECT_GE(log.feedback[i].moves_tried, log.feedback[i - 1].moves_tried);
  }
  const std::vector<std::string> stages = {"roadmap loading", "monotone search", "grasp model",
                                           "perturbations",   "improving",       "validating"};
  for (const auto& f : log.feedback)
    EXPECT_NE(std::find(stages.begin(), stages.end(), f.stage), stages.end()) << f.stage;
}

// A cancel stops a long search within 0.5 s (measured from the cancel request to the preempted
// result, which comes once the search has returned), and the node plans the next goal.
TEST_F(RearrangeAction, CancelStopsTheSearchWithinHalfASecondAndTheNodePlansAgain) {
  FeedbackLog log;
  // Twelve objects under mRS (backtracking over orders) with ten minutes: a long search.
  send(*client_, drawnGoal(12, 3, "mRS", 600), log);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(120);
  while (log.movesTried() < 2 && ros::WallTime::now() < until && !client_->getState().isDone())
    ros::WallDuration(0.01).sleep();
  ASSERT_FALSE(client_->getState().isDone())
      << "the search ended before it could be cancelled: " << client_->getState().getText();
  ASSERT_GE(log.movesTried(), 2) << "the search never got going";
  const auto cancelled = Clock::now();
  client_->cancelGoal();
  ASSERT_TRUE(client_->waitForResult(ros::Duration(60))) << "the search did not stop";
  const double latency = secondsBetween(cancelled, Clock::now());
  std::printf("[rearrange] cancelled after %ld moves; preempted result %.3f s after the cancel\n", log.movesTried(),
              latency);
  EXPECT_EQ(client_->getState(), actionlib::SimpleClientGoalState::PREEMPTED) << client_->getState().getText();
  EXPECT_EQ(client_->getResult()->message, "cancelled");
  EXPECT_FALSE(client_->getResult()->success);
  EXPECT_LE(latency, 0.5) << "the search must stop within 0.5 s of a cancel";

  // Ready for the next goal at once.
  FeedbackLog next;
  send(*client_, drawnGoal(4, 2, "CIRS", 120), next);
  ASSERT_TRUE(client_->waitForResult(ros::Duration(300)));
  EXPECT_EQ(client_->getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << client_->getState().getText();
  EXPECT_TRUE(client_->getResult()->success) << client_->getResult()->message;
}

// A goal the node cannot plan is aborted with the reason.
TEST_F(RearrangeAction, BadGoalAbortedWithItsReason) {
  FeedbackLog log;
  send(*client_, drawnGoal(4, 1, "nonsense", 10), log);
  ASSERT_TRUE(client_->waitForResult(ros::Duration(60)));
  EXPECT_EQ(client_->getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(client_->getResult()->message.find("unknown method 'nonsense'"), std::string::npos)
      << client_->getResult()->message;
}
