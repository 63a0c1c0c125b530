// The node's messages built without a master: the ~plan response from a planner result, the
// ~rearrange result from that response, the joint trajectory from timed samples, joint states.
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <string>
#include <vector>

#include "plan_messages.h"

using namespace shelf_ros;

namespace {

constexpr int kDof = 3;

RobotNames names() { return {"base", {"a", "b", "c"}}; }

shelf::JointVector joints(double a, double b, double c) {
  shelf::JointVector q(kDof);
  q << a, b, c;
  return q;
}

std::vector<shelf::TrajectorySample> twoSamples() {
  std::vector<shelf::TrajectorySample> x(2);
  x[0].q = joints(0, 0, 0);
  x[0].qd = joints(0, 0, 0);
  x[0].qdd = joints(1, 2, 3);
  x[1].q = joints(0.5, -0.5, 1);
  x[1].qd = joints(0, 0, 0);
  x[1].qdd = joints(0, 0, 0);
  x[1].t = 1.25;
  return x;
}

shelf::PlanResult solved() {
  shelf::PlanResult r;
  r.status = shelf::PlanStatus::Solved;
  r.message = "solved";
  r.method = "PERTS(CIRS)";
  r.objects = 2;
  r.stats.actions = 3;
  r.stats.buffers = 1;
  r.stats.planning_seconds = 1.5;
  r.order = {7, 4, 7};
  return r;
}

// A message as it goes on the wire.
template <class Message>
std::vector<uint8_t> wireBytes(const Message& m) {
  std::vector<uint8_t> bytes(ros::serialization::serializationLength(m));
  ros::serialization::OStream stream(bytes.data(), static_cast<uint32_t>(bytes.size()));
  ros::serialization::serialize(stream, m);
  return bytes;
}

}  // namespace

TEST(PlanMessages, TrajectoryCarriesEverySampleFromItsStart) {
  const auto x = twoSamples();
  const trajectory_msgs::JointTrajectory t = toJointTrajectory(x, names());
  EXPECT_EQ(t.header.frame_id, "base");
  EXPECT_EQ(t.header.stamp, ros::Time(0));
  EXPECT_EQ(t.joint_names, names().joints);
  ASSERT_EQ(t.points.size(), 2u);
  EXPECT_EQ(t.points[1].positions, (std::vector<double>{0.5, -0.5, 1}));
  EXPECT_EQ(t.points[0].accelerations, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(t.points[1].velocities, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(t.points[0].time_from_start, ros::Duration(0));
  EXPECT_EQ(t.points[1].time_from_start, ros::Duration(1.25));
}

TEST(PlanMessages, JointStateNamesTheJointsAndKeepsItsStorage) {
  sensor_msgs::JointState js;
  fillJointState(joints(1, 2, 3), ros::Time(5), names(), js);
  EXPECT_EQ(js.name, names().joints);
  EXPECT_EQ(js.position, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(js.header.stamp, ros::Time(5));
  const double* storage = js.position.data();
  fillJointState(joints(4, 5, 6), ros::Time(6), names(), js);
  EXPECT_EQ(js.position, (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(js.position.data(), storage);
}

TEST(PlanMessages, SolvedPlanGivesItsCountsTrajectoryAndSummary) {
  shelf_rearrangement::Plan::Response res;
  fillPlanResponse(solved(), "CIRS", twoSamples(), "", names(), res);
  EXPECT_TRUE(res.success);
  EXPECT_EQ(res.message, "solved: PERTS(CIRS): 2 objects, 3 actions, 1 buffers, 1.50 s");
  EXPECT_EQ(res.objects, 2);
  EXPECT_EQ(res.actions, 3);
  EXPECT_EQ(res.buffers, 1);
  EXPECT_EQ(res.planning_time, 1.5);
  EXPECT_EQ(res.order, (std::vector<int>{7, 4, 7}));
  EXPECT_EQ(res.trajectory.points.size(), 2u);
  EXPECT_EQ(res.execution_seconds, 1.25);
}

TEST(PlanMessages, SummaryNamesTheRequestedMethodWhenTheResultNamesNone) {
  shelf::PlanResult r = solved();
  r.method.clear();
  EXPECT_EQ(planSummary(r, "mRS"), "mRS: 2 objects, 3 actions, 1 buffers, 1.50 s");
}

TEST(PlanMessages, NoPlanSaysWhyAndCarriesNoTrajectory) {
  shelf::PlanResult r;
  r.objects = 4;
  r.message = "time limit reached";
  r.stats.planning_seconds = 2.0;
  shelf_rearrangement::Plan::Response res;
  fillPlanResponse(r, "CIRS", {}, "", names(), res);
  EXPECT_FALSE(res.success);
  EXPECT_EQ(res.message, "time limit reached");
  EXPECT_EQ(res.objects, 4);
  EXPECT_EQ(res.planning_time, 2.0);
  EXPECT_TRUE(res.trajectory.points.empty());
  EXPECT_EQ(res.execution_seconds, 0.0);

  r.message.clear();
  fillPlanResponse(r, "CIRS", {}, "", names(), res);
  EXPECT_EQ(res.message, "no plan found");
}

TEST(PlanMessages, FoundButRejectedPlanIsNoPlan) {
  shelf::PlanResult r = solved();
  r.status = shelf::PlanStatus::Invalid;
  r.message = "planner's solution rejected by the validator: collision";
  shelf_rearrangement::Plan::Response res;
  fillPlanResponse(r, "CIRS", twoSamples(), "", names(), res);
  EXPECT_FALSE(res.success);
  EXPECT_EQ(res.message, r.message);
  EXPECT_TRUE(res.trajectory.points.empty());
  EXPECT_EQ(res.actions, 3);
}

TEST(PlanMessages, SolvedPlanThatCouldNotBeTimedFails) {
  shelf_rearrangement::Plan::Response res;
  fillPlanResponse(solved(), "CIRS", {}, "the plan could not be timed: empty", names(), res);
  EXPECT_FALSE(res.success);
  EXPECT_EQ(res.message, "the plan could not be timed: empty");
  EXPECT_EQ(res.objects, 2);
  EXPECT_TRUE(res.trajectory.points.empty());
}

// The action's result lists the response's fields in the same order: equal bytes on the wire
// mean every field was carried over, including one added to both later.
TEST(PlanMessages, RearrangeResultCarriesEveryFieldOfThePlanResponse) {
  for (const bool timed : {true, false}) {
    shelf_rearrangement::Plan::Response res;
    fillPlanResponse(solved(), "CIRS", timed ? twoSamples() : std::vector<shelf::TrajectorySample>(), "not timed",
                     names(), res);
    const std::vector<uint8_t> expected = wireBytes(res);
    const shelf_rearrangement::RearrangeResult result = rearrangeResult(std::move(res));
    EXPECT_EQ(wireBytes(result), expected) << (timed ? "solved" : "not timed");
    EXPECT_EQ(result.success, timed);
    EXPECT_EQ(result.order, (std::vector<int>{7, 4, 7}));
    EXPECT_EQ(result.trajectory.points.size(), timed ? 2u : 0u);
  }
}
