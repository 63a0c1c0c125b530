// The ~rearrange action of planner_node: ~plan's job with feedback while it runs and a cancel
// that stops the search. actionlib runs each goal on its own thread; the plan itself runs on
// one more, so that this one can send feedback and watch for a cancel at a steady rate.
#include <chrono>
#include <thread>
#include <utility>

#include "planner_node.h"

namespace shelf_ros {
namespace {

// How often a running goal sends feedback (the action promises at least every 0.5 s) and how
// often it looks for a cancel request (the search stops within 0.5 s of one).
constexpr double kFeedbackPeriod = 0.2;
constexpr double kCancelPollPeriod = 0.02;

}  // namespace

void PlannerNode::onRearrangeGoal(const shelf_rearrangement::RearrangeGoalConstPtr& goal) {
  const auto t0 = Clock::now();
  shelf_rearrangement::RearrangeResult result;
  PlanJob job;
  if (!jobFromGoal(*goal, job, result.message) || !checkJob(job, result.message)) {
    ROS_WARN("planner_node: rearrange goal rejected: %s", result.message.c_str());
    rearrange_server_->setAborted(result, result.message);
    return;
  }
  const std::shared_ptr<shelf::RearrangementPlanner> planner = waitForPlanner(t0, result.message);
  if (!planner) {
    if (cancelRequested())
      rearrange_server_->setPreempted(result, result.message);
    else
      rearrange_server_->setAborted(result, result.message);
    return;
  }
  shelf_rearrangement::Plan::Response res;
  const bool cancelled = planWithFeedback(job, *planner, t0, res);
  result = rearrangeResult(std::move(res));
  if (cancelled)
    rearrange_server_->setPreempted(result, result.message);
  else if (result.success)
    rearrange_server_->setSucceeded(result, result.message);
  else
    rearrange_server_->setAborted(result, result.message);
}

bool PlannerNode::jobFromGoal(const shelf_rearrangement::RearrangeGoal& goal, PlanJob& job, std::string& why) {
  job.instance_file = goal.instance_file;
  job.objects = goal.object_count;
  job.seed = goal.seed;
  job.method = goal.method;
  job.local_only = goal.local_only;
  job.time_limit = goal.time_limit;
  if (goal.objects.objects.empty()) return true;
  job.has_instance = messageInstance(goal.objects, "rearrange goal", job.instance, why);
  return job.has_instance;
}

std::shared_ptr<shelf::RearrangementPlanner> PlannerNode::waitForPlanner(Clock::time_point t0, std::string& why) {
  shelf::PlanProgress loading;
  loading.stage = shelf::PlanStage::LoadingRoadmap;
  for (;;) {
    std::shared_ptr<shelf::RearrangementPlanner> planner = readyPlanner(why);
    if (planner) return planner;
    {
      std::lock_guard<std::mutex> lock(planner_mutex_);
      if (!planner_error_.empty()) return nullptr;
    }
    if (cancelRequested()) {
      why = "cancelled while the roadmap was loading";
      return nullptr;
    }
    publishFeedback(loading, t0);
    ros::WallDuration(kFeedbackPeriod).sleep();
  }
}

bool PlannerNode::planWithFeedback(PlanJob& job, shelf::RearrangementPlanner& planner, Clock::time_point t0,
                                   shelf_rearrangement::Plan::Response& res) {
  std::atomic<bool> cancel{false}, done{false};
  {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    progress_ = shelf::PlanProgress();
  }
  job.cancel = &cancel;
  job.on_progress = [this](const shelf::PlanProgress& p) {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    progress_ = p;
  };
  std::thread worker([&] {
    runPlanJob(job, planner, res);
    done = true;
  });
  Clock::time_point cancelled_at;
  double last_feedback = -kFeedbackPeriod;
  while (!done) {
    if (!cancel && cancelRequested()) {
      cancel = true;
      cancelled_at = Clock::now();
    }
    if (secondsSince(t0) - last_feedback >= kFeedbackPeriod) {
      last_feedback = secondsSince(t0);
      shelf::PlanProgress now;
      {
        std::lock_guard<std::mutex> lock(progress_mutex_);
        now = progress_;
      }
      publishFeedback(now, t0);
    }
    ros::WallDuration(kCancelPollPeriod).sleep();
  }
  worker.join();
  if (cancel)
    ROS_INFO("planner_node: rearrange goal cancelled; the search stopped %.3f s after the request",
             secondsSince(cancelled_at));
  return cancel;
}

void PlannerNode::publishFeedback(const shelf::PlanProgress& progress, Clock::time_point t0) {
  shelf_rearrangement::RearrangeFeedback feedback;
  feedback.stage = shelf::planStageName(progress.stage);
  feedback.elapsed = secondsSince(t0);
  feedback.moves_tried = progress.moves_tried;
  feedback.best_buffers = progress.best_buffers;
  rearrange_server_->publishFeedback(feedback);
}

bool PlannerNode::cancelRequested() { return rearrange_server_->isPreemptRequested() || !ros::ok(); }

}  // namespace shelf_ros
