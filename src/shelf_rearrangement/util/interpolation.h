#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace shelf {

// Joint-space interpolation steps of at most `step` (max-norm) between two configurations:
// the number of segments; waypoint i of n is from + (to - from) * i / n. Shared by every
// motion check so that planner and validator visit the same waypoints.
template <class From, class To>
int interpolationSegments(const Eigen::MatrixBase<From>& from, const Eigen::MatrixBase<To>& to, double step) {
  const double d = (to - from).cwiseAbs().maxCoeff();
  return std::max(1, static_cast<int>(std::ceil(d / step - 1e-9)));
}

}  // namespace shelf
