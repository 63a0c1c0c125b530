#pragma once
#include <Eigen/Geometry>

namespace shelf {

// The validator's own planar geometry. CollisionWorld decides a shape against an upright object
// by a similar planar shadow; this one is written apart from it on purpose, so that a mistake in
// the planner's geometry cannot hide in the check of its plans.
//
// Exact box-against-upright-cylinder penetration. The cylinder is {|xy - axis| <= r,
// z0 <= z <= z1}. Each of the box's 6 face polygons is clipped (Sutherland-Hodgman) to the slab
// z0 <= z <= z1; every vertex of the cut box B ∩ slab lies on a face, so the kept vertices,
// projected to xy, span the cut's planar shadow (a convex polygon, their hull). Interiors overlap
// iff the box's z range overlaps the slab's by more than kTouch and the axis lies strictly (by
// more than kTouch) within r of the shadow. Returns the signed planar depth: r - distance(axis,
// shadow) when the axis is outside the shadow, r + distance to its boundary inside; <= 0 (or
// -inf with no z overlap) means clear.
constexpr double kTouch = 1e-9;  // m: touching within this is clear
double boxIntoUprightCylinder(const Eigen::Isometry3d& box, const Eigen::Vector3d& half, const Eigen::Vector2d& axis,
                              double r, double z0, double z1);

}  // namespace shelf
