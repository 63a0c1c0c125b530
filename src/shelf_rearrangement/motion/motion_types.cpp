#include "shelf_rearrangement/motion/motion_types.h"

namespace shelf {

const char* kindName(TrajectorySegment::Kind k) {
  switch (k) {
    case TrajectorySegment::Kind::Transit: return "transit";
    case TrajectorySegment::Kind::Approach: return "approach";
    case TrajectorySegment::Kind::Lift: return "lift";
    case TrajectorySegment::Kind::Transfer: return "transfer";
    case TrajectorySegment::Kind::Place: return "place";
    case TrajectorySegment::Kind::Lower: return "lower";
    case TrajectorySegment::Kind::Retreat: return "retreat";
  }
  return "?";
}

}  // namespace shelf
