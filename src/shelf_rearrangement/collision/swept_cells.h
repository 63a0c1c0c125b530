#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

#include "shelf_rearrangement/scene/cell_mask.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf {

using BoxCorners = std::array<Eigen::Vector3d, 8>;

// The planar shadow of a convex body given by `count` points (its hull): the convex hull, in
// the xy plane, of the part of the body inside the slab lo <= z <= hi. Built from the points in
// the slab and the slab-plane crossings of every point-to-point segment (the hull's edges are
// among them). `scratch` and `hull` are reused buffers. An empty hull: the body misses the slab.
void slabShadow(const Eigen::Vector3d* points, int count, double lo, double hi, std::vector<Eigen::Vector2d>& scratch,
                std::vector<Eigen::Vector2d>& hull);
// Distance from p to a convex polygon in counter-clockwise order (0 inside).
double distanceToPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);

// Grid cells whose standing cylinder a box can touch anywhere on a joint-linear motion between
// two configurations, given the box's corners at both ends.
//
// Why this is sound: along the motion every point of the box stays within `deviation` of the
// straight blend of its two end positions (the chord bound R * (sum |dq|)^2 / 8 of a revolute
// chain), and the blends of all points lie in the convex hull H of the 16 corners. A cylinder
// of radius r on [z0, z1] can only be touched within `clearance` if some point of H lies in the
// slab [z0 - c, z1 + c] (c = clearance + deviation) within r + c of the cylinder's axis in the
// plane, i.e. if the axis is that close to the projection of H intersected with the slab. That
// projection is the planar hull of the corners inside the slab and of the slab-plane crossings
// of every corner-to-corner segment (the edges of H are among them).
class SweptCellLabeler {
 public:
  explicit SweptCellLabeler(const Scene& scene);
  // Adds to `cells` every cell the swept box may touch within `clearance` (+ `deviation`).
  void add(const BoxCorners& a, const BoxCorners& b, double clearance, double deviation, CellMask& cells);

 private:
  const Scene& scene_;
  std::vector<Eigen::Vector2d> points_, hull_;
};

}  // namespace shelf
