// Integration test of planner_node under load: while a playback runs, 20 ~plan requests arrive
// at once from 20 threads, in two batches of the same request. Every request is answered (a plan, or the node's
// busy refusal: it plans one request at a time), the node keeps answering afterwards, and its
// resident memory does not grow from the first batch to the second.
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <atomic>
#include <condition_variable>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>
#include <vector>

#include "planner_client.h"
#include "shelf_rearrangement/GenerateInstance.h"
#include "shelf_rearrangement/Plan.h"

namespace {

constexpr int kRequests = 20;
const char* const kBusy = "a plan is already running";

// The node's process id, asked of the node itself through its XML-RPC slave API (getPid), so
// the test reads the right process even when other ROS graphs run on the machine.
int nodePid(const std::string& node) {
  XmlRpc::XmlRpcValue args, result, uri;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, uri, true)) return -1;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(uri), host, port)) return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue pid_args, pid_result;
  pid_args[0] = ros::this_node::getName();
  if (!client.execute("getPid", pid_args, pid_result) || pid_result.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      pid_result.size() < 3 || static_cast<int>(pid_result[0]) != 1)
    return -1;
  return static_cast<int>(pid_result[2]);
}

// VmRSS of a process in kB (-1 when it is gone).
long residentKb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

using shelf_test::callPlan;
using shelf_test::drawnRequest;

struct Answer {
  bool called = false;
  shelf_rearrangement::Plan::Request request;
  shelf_rearrangement::Plan::Response response;
};

class PlanLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService("/planner_node/plan", ros::Duration(30)));
    ASSERT_TRUE(ros::service::waitForService("/planner_node/execute", ros::Duration(5)));
    ASSERT_TRUE(shelf_test::waitForPlannerReady(300)) << "planner_node never said it is ready to plan";
    joint_sub = nh.subscribe("/joint_states", 100, &PlanLoad::onJoints, this);
  }
  void onJoints(const sensor_msgs::JointState&) { ++joint_states; }

  // Plans and starts its playback: the state the node is in when a batch arrives.
  void startPlayback() {
    const auto srv = callPlan(drawnRequest(4, 1, 20));
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    std_srvs::Trigger exec;
    ASSERT_TRUE(ros::service::call("/planner_node/execute", exec));
    ASSERT_TRUE(exec.response.success) << exec.response.message;
  }

  // kRequests ~plan calls of one request released at the same moment, one ServiceClient per
  // thread. One request for all: which of them the node plans depends on the order they arrive
  // in, and the memory comparison between batches needs the same plans in both.
  std::vector<Answer> batch(int objects, int seed) {
    std::vector<Answer> answers(kRequests);
    std::mutex m;
    std::condition_variable cv;
    int ready = 0;
    bool go = false;
    std::vector<std::thread> threads;
    for (int i = 0; i < kRequests; ++i)
      threads.emplace_back([&, i] {
        ros::ServiceClient client = nh.serviceClient<shelf_rearrangement::Plan>("/planner_node/plan");
        shelf_rearrangement::Plan srv;
        srv.request = drawnRequest(objects, seed, 5);
        {
          std::unique_lock<std::mutex> lock(m);
          ++ready;
          cv.notify_all();
          cv.wait(lock, [&] { return go; });
        }
        answers[i].called = client.call(srv);
        answers[i].request = srv.request;
        answers[i].response = srv.response;
      });
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return ready == kRequests; });
      go = true;
    }
    cv.notify_all();
    for (auto& t : threads) t.join();
    return answers;
  }

  // Every request answered: a plan for the requested objects, or the busy refusal.
  static int expectAllAnswered(const std::vector<Answer>& answers) {
    int plans = 0;
    for (std::size_t i = 0; i < answers.size(); ++i) {
      const Answer& a = answers[i];
      EXPECT_TRUE(a.called) << "request " << i << " got no response";
      if (a.response.success) {
        ++plans;
        EXPECT_EQ(a.response.objects, static_cast<int>(a.request.objects)) << "request " << i;
        EXPECT_GE(a.response.trajectory.points.size(), 2u) << "request " << i;
      } else {
        EXPECT_NE(a.response.message.find(kBusy), std::string::npos) << "request " << i << ": " << a.response.message;
      }
    }
    return plans;
  }

  ros::NodeHandle nh;
  ros::Subscriber joint_sub;
  std::atomic<int> joint_states{0};
};

TEST_F(PlanLoad, TwentyAtOnceAreAllAnsweredAndMemoryStaysFlat) {
  startPlayback();
  const int pid = nodePid("/planner_node");
  ASSERT_GT(pid, 0) << "cannot find planner_node's process";
  const long before = residentKb(pid);

  const auto first = batch(4, 3);
  const int first_plans = expectAllAnswered(first);
  const long after_first = residentKb(pid);

  startPlayback();
  const int states_before = joint_states;
  const auto second = batch(4, 3);
  const int second_plans = expectAllAnswered(second);
  const long after_second = residentKb(pid);

  std::cout << "[plan load] plans per batch " << first_plans << " and " << second_plans << " of " << kRequests
            << "; VmRSS " << before << " kB before, " << after_first << " after batch 1, " << after_second
            << " after batch 2 (growth " << after_second - after_first << " kB)" << std::endl;
  EXPECT_GE(first_plans, 1) << "the first request of a batch to arrive plans";
  EXPECT_GE(second_plans, 1) << "the first request of a batch to arrive plans";
  // Batch 2 repeats batch 1's request. The node hands a plan's working memory (about 4 MB)
  // back to the system when the plan ends, so a batch leaves the node within a few hundred kB
  // of where it was; 3 MB is well above that, and below what keeping the working memory of a
  // plan, or 150 kB for each of the 20 requests, would add.
  ASSERT_GT(after_first, 0);
  ASSERT_GT(after_second, 0) << "planner_node is gone";
#ifndef __SANITIZE_ADDRESS__
  EXPECT_LT(after_second - after_first, 3 * 1024) << "kB of growth from batch 1 to batch 2";
#else
  // AddressSanitizer holds freed memory in its quarantine (the node grew 105 MB from batch 1 to
  // batch 2 there): RSS says nothing about leaks, which LeakSanitizer checks at the node's exit.
#endif

  // The node is still up, answers its services and keeps publishing joint states.
  EXPECT_EQ(nodePid("/planner_node"), pid);
  shelf_rearrangement::GenerateInstance gen;
  gen.request.objects = 3;
  gen.request.seed = 2;
  ASSERT_TRUE(ros::service::call("/planner_node/generate_instance", gen));
  EXPECT_TRUE(gen.response.success) << gen.response.message;
  const auto last = callPlan(drawnRequest(3, 2, 10));
  EXPECT_TRUE(last.response.success) << last.response.message;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10);
  while (joint_states < states_before + 10 && ros::WallTime::now() < until) ros::WallDuration(0.05).sleep();
  EXPECT_GE(joint_states, states_before + 10) << "joint_states stopped";
}

}  // namespace
