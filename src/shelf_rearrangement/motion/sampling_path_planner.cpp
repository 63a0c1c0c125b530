#include "shelf_rearrangement/motion/sampling_path_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

namespace shelf {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// Longest motion RRT-Connect adds to a tree (radians, joint-space Euclidean). Inside the shelf
// the free space is a few centimetres wide: long steps mostly collide, short ones make deep trees.
constexpr double kRange = 0.3;

JointVector toJoints(const ob::State* s, int dof) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(v, dof);
}

// What the checks of the query in progress see.
struct QueryScene {
  const StandingObjects* objects = nullptr;
  bool holding = false;
  long samples = 0;
};

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed, QueryScene& query)
      : RealVectorStateSampler(space), query_(query) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    ++query_.samples;
    RealVectorStateSampler::sampleUniform(state);
  }

 private:
  QueryScene& query_;
};

class ExactStateCheck : public ob::StateValidityChecker {
 public:
  ExactStateCheck(const ob::SpaceInformationPtr& si, MotionChecker& checker, const QueryScene& query, int dof)
      : StateValidityChecker(si), checker_(checker), query_(query), dof_(dof) {}
  bool isValid(const ob::State* s) const override {
    return checker_.configurationValid(toJoints(s, dof_), *query_.objects, query_.holding, MotionChecker::Statics::All);
  }

 private:
  MotionChecker& checker_;
  const QueryScene& query_;
  int dof_;
};

class ExactMotionCheck : public ob::MotionValidator {
 public:
  ExactMotionCheck(const ob::SpaceInformationPtr& si, MotionChecker& checker, const QueryScene& query, int dof)
      : MotionValidator(si), checker_(checker), query_(query), dof_(dof) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return checker_.segmentValid(toJoints(a, dof_), toJoints(b, dof_), *query_.objects, query_.holding,
                                 MotionChecker::Statics::All);
  }
  // RRT-Connect does not ask where a motion first fails; answered conservatively.
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(a, b)) return true;
    if (last_valid.first) si_->copyState(last_valid.first, a);
    last_valid.second = 0.0;
    return false;
  }

 private:
  MotionChecker& checker_;
  const QueryScene& query_;
  int dof_;
};

}  // namespace

struct SamplingPathPlanner::Ompl {
  int dof = 0;
  QueryScene query;
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  std::uint_fast32_t next_seed = 0;
};

SamplingPathPlanner::SamplingPathPlanner(MotionChecker& checker, unsigned seed)
    : ompl_(std::make_unique<Ompl>()), seed_(seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // a query that fails is expected, not news
  const RobotModel& robot = checker.world().kinematics().robot();
  Ompl& o = *ompl_;
  o.dof = robot.dof();
  o.space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(o.dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(o.dof));
  for (int i = 0; i < o.dof; ++i) {
    bounds.setLow(static_cast<unsigned>(i), robot.lower()[i]);
    bounds.setHigh(static_cast<unsigned>(i), robot.upper()[i]);
  }
  o.space->setBounds(bounds);
  Ompl* self = &o;
  o.space->setStateSamplerAllocator([self](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(space, self->next_seed, self->query);
  });
  o.si = std::make_shared<ob::SpaceInformation>(o.space);
  o.si->setStateValidityChecker(std::make_shared<ExactStateCheck>(o.si, checker, o.query, o.dof));
  o.si->setMotionValidator(std::make_shared<ExactMotionCheck>(o.si, checker, o.query, o.dof));
  o.si->setup();
}

SamplingPathPlanner::~SamplingPathPlanner() = default;

bool SamplingPathPlanner::plan(const JointVector& from, const JointVector& to, const StandingObjects& objects,
                               bool holding, long max_samples, const Deadline& deadline,
                               std::vector<JointVector>& path) {
  Ompl& o = *ompl_;
  o.query = {&objects, holding, 0};
  o.next_seed = static_cast<std::uint_fast32_t>(seed_) * 2654435761u + static_cast<std::uint_fast32_t>(queries_);
  ++queries_;
  ob::ScopedState<ob::RealVectorStateSpace> start(o.space), goal(o.space);
  for (int i = 0; i < o.dof; ++i) {
    start[static_cast<unsigned>(i)] = from[i];
    goal[static_cast<unsigned>(i)] = to[i];
  }
  // RRT-Connect given an invalid goal would wait for a valid one until the deadline.
  if (!o.si->isValid(start.get()) || !o.si->isValid(goal.get())) return false;
  auto problem = std::make_shared<ob::ProblemDefinition>(o.si);
  problem->setStartAndGoalStates(start, goal);
  og::RRTConnect rrt(o.si);
  rrt.setRange(kRange);
  rrt.setNearestNeighbors<ompl::NearestNeighborsGNATNoThreadSafety>();
  rrt.setProblemDefinition(problem);
  rrt.setup();
  const ob::PlannerTerminationCondition stop([&] { return o.query.samples >= max_samples || deadline.expired(); });
  if (rrt.solve(stop) != ob::PlannerStatus::EXACT_SOLUTION) return false;

  path.clear();
  for (const ob::State* s : problem->getSolutionPath()->as<og::PathGeometric>()->getStates())
    path.push_back(toJoints(s, o.dof));
  path.front() = from;  // the ends exactly as given, not as copied through the state space
  path.back() = to;
  ++solved_;
  return true;
}

}  // namespace shelf
