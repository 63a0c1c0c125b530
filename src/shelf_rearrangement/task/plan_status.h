#pragma once

namespace shelf {

// How a plan request ended. Every decision about an outcome reads this; the message beside it
// (PlanResult::message) is for people.
enum class PlanStatus {
  Solved,               // a plan, passed by the independent validator
  Invalid,              // a plan the validator rejected
  TimeLimit,            // the time limit ended the search before a plan
  NoMonotonePlan,       // the monotone solver alone searched to the end: no plan without buffers
  SearchExhausted,      // PERTS had no perturbation left to try (or hit its cap) without a plan
  NoGraspAtStart,       // proved unsolvable: an object no grasp reaches where it stands
  NoGraspAtGoal,        // proved unsolvable: a goal no grasp reaches
  BlockedInEveryOrder,  // proved unsolvable by PERTS's buffer bound: some grasp stays blocked
  Error,                // the planner threw (an unknown method, a failure); also a result not yet set
};

// The planner returned a plan, whether or not the validator passed it.
constexpr bool planFound(PlanStatus s) { return s == PlanStatus::Solved || s == PlanStatus::Invalid; }

constexpr bool provedUnsolvable(PlanStatus s) {
  return s == PlanStatus::NoGraspAtStart || s == PlanStatus::NoGraspAtGoal || s == PlanStatus::BlockedInEveryOrder;
}

}  // namespace shelf
