#pragma once
#include <functional>
#include <utility>

namespace shelf {

// The stages of one plan, in the order they come (the roadmap is loaded once, before the first).
enum class PlanStage { LoadingRoadmap, MonotoneSearch, GraspModel, Perturbations, Improving, Validating };

inline const char* planStageName(PlanStage s) {
  switch (s) {
    case PlanStage::LoadingRoadmap: return "roadmap loading";
    case PlanStage::MonotoneSearch: return "monotone search";
    case PlanStage::GraspModel: return "grasp model";
    case PlanStage::Perturbations: return "perturbations";
    case PlanStage::Improving: return "improving";
    case PlanStage::Validating: return "validating";
  }
  return "unknown";
}

struct PlanProgress {
  PlanStage stage = PlanStage::MonotoneSearch;
  long moves_tried = 0;   // motion queries of the search so far
  int best_buffers = -1;  // buffers of the best plan found so far (-1: none yet)
};

// Where a search reports how far it got: every stage change and every move tried goes to the
// callback, on the planning thread (a front end that wants a steady rate samples the latest).
// Without a callback each report is one branch.
class ProgressReporter {
 public:
  using Callback = std::function<void(const PlanProgress&)>;
  explicit ProgressReporter(Callback callback = {}) : callback_(std::move(callback)) {}
  void stage(PlanStage s) {
    now_.stage = s;
    send();
  }
  // The search's own count, which includes every moveTried() reported since the last one.
  void movesTried(long n) {
    now_.moves_tried = n;
    send();
  }
  void moveTried() {
    ++now_.moves_tried;
    send();
  }
  void bestBuffers(int buffers) {
    now_.best_buffers = buffers;
    send();
  }
  const PlanProgress& now() const { return now_; }

 private:
  void send() const {
    if (callback_) callback_(now_);
  }
  Callback callback_;
  PlanProgress now_;
};

}  // namespace shelf
