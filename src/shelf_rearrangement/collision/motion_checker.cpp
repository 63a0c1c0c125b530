#include "shelf_rearrangement/collision/motion_checker.h"

#include "shelf_rearrangement/util/interpolation.h"

namespace shelf {

int MotionChecker::segments(const JointVector& a, const JointVector& b) const {
  return interpolationSegments(a, b, collision_.check_step);
}

void MotionChecker::poseAt(const JointVector& a, const JointVector& b, int i, int n, bool holding) {
  world_.setConfiguration(a + (b - a) * (static_cast<double>(i) / n), holding ? &held_ : nullptr);
  ++checks_;
}

bool MotionChecker::segmentValid(const JointVector& a, const JointVector& b, const StandingObjects& objects,
                                 bool holding, Statics statics, bool a_checked) {
  const int n = segments(a, b);
  return coarseToFine(n, !a_checked, [&](int i) {
    return configurationValid(a + (b - a) * (static_cast<double>(i) / n), objects, holding, statics);
  });
}

bool MotionChecker::configurationValid(const JointVector& q, const StandingObjects& objects, bool holding,
                                       Statics statics) {
  const double margin = collision_.safety_margin;
  world_.setConfiguration(q, holding ? &held_ : nullptr);
  ++checks_;
  const bool on_support = statics == Statics::AllOnSupport;
  if ((statics == Statics::All || on_support) && !world_.robotValid(margin)) return false;
  if (holding && statics != Statics::None && !world_.heldValid(margin, collision_.max_held_tilt, on_support))
    return false;
  return world_.clearOfObjects(objects.xy, objects.count, margin);
}

}  // namespace shelf
