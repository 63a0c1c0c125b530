#pragma once
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

#include "shelf_rearrangement/collision/held_object.h"
#include "shelf_rearrangement/collision/swept_cells.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/scene/cell_mask.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf {

// Collision checking on Bullet's convex shapes (transforms, bounding boxes, GJK/EPA), after an
// axis-aligned bounding-box cull. Box against box (all links and the shelf) is decided by the
// separating-axis test, exact for boxes and far cheaper than GJK. A shape against a standing
// object (an upright cylinder) is decided in the plane: the shape's box, cut to the objects'
// height slab widened by the margin, casts a convex shadow; it touches the object when the
// object's axis comes within radius + margin of that shadow. This never misses a contact (it
// errs by at most the margin at box corners), is the same test the edge labels use, and
// replaces Bullet's GJK distance there, which misjudged a few box-cylinder penetrations of
// several millimetres as clear. An upright held object against an object is two circles. Usage: setConfiguration(q[,
// held]) once, then any of the queries. One per thread; a query allocates nothing.
//
// `margin` is a clearance: two shapes closer than it count as touching (negative margins are
// not supported). Objects are the scene's upright cylinders standing on the shelf surface.
class CollisionWorld {
 public:
  CollisionWorld(const Scene& scene, std::shared_ptr<const RobotModel> robot, const IkSettings& ik);
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const Scene& scene() const { return scene_; }
  Kinematics& kinematics() { return kin_; }

  void setConfiguration(const JointVector& q, const HeldObject* held = nullptr);

  // Robot against the shelf and itself (non-adjacent, non-disabled link pairs).
  bool robotValid(double margin) const;
  // Held object upright within max_tilt and clear of the shelf and the robot links not rigid
  // with the tool. `on_support`: the lift right after a grasp or the lowering right before a
  // release, where the object stands on (or just above) the surface under it: against the shelf
  // boxes whose top is that surface it must not go deeper than the IK's position tolerance, the
  // error a grasp configuration may have; everything else keeps the margin.
  bool heldValid(double margin, double max_tilt, bool on_support = false) const;
  // The held object's axis from the vertical, radians, at the last configuration set.
  double heldTilt() const;
  // Robot (and held object) against cylinders standing at `objects` (x, y of the axes).
  bool clearOfObjects(const Eigen::Vector2d* objects, int count, double margin) const;
  // Everything at once: the scene with these objects, a held object upright within max_tilt.
  bool valid(const Eigen::Vector2d* objects, int count, double margin, double max_tilt) const {
    return robotValid(margin) && (!has_held_ || heldValid(margin, max_tilt)) && clearOfObjects(objects, count, margin);
  }
  // Grid cells where a standing object would touch the robot / the held object.
  CellMask armCells(double margin) const;
  CellMask heldCells(double margin) const;

  // Corners of every robot shape's box (cylinders and spheres: their bounding boxes) and of the
  // held object's bounding box, at the last configuration set: the input of SweptCellLabeler.
  void boxCorners(std::vector<BoxCorners>& robot, BoxCorners& held) const;
  // A bound on the distance of any robot point (`held` included) from the base: the R of the
  // chord bound R * (sum |dq|)^2 / 8 on how far a joint-linear motion strays from the chord.
  double reachBound(const HeldObject& held) const;

  // Tool pose of the last configuration set.
  const Eigen::Isometry3d& toolPose() const { return link_poses_.back(); }
  const std::vector<Eigen::Isometry3d>& linkPoses() const { return link_poses_; }

 private:
  struct Shape {
    std::unique_ptr<btConvexShape> shape;
    int link = -1;                                   // -1 for static shelf boxes and the held object
    btTransform local = btTransform::getIdentity();  // link frame -> shape
    btTransform world = btTransform::getIdentity();
    btVector3 aabb_min{0, 0, 0}, aabb_max{0, 0, 0};
    bool is_box = false;
    bool support = false;    // a shelf box whose top is the surface the objects stand on
    btVector3 half_extents;  // the box, or the bounding box of a cylinder or sphere
    // Planar shadow of the shape within the objects' height slab (see objectTouches), cached
    // per configuration and margin.
    mutable std::vector<Eigen::Vector2d> shadow;
    mutable long shadow_stamp = -1;
    mutable double shadow_margin = -1.0;
  };
  const std::vector<Eigen::Vector2d>& shadowOf(const Shape& s, double margin) const;
  static void cornersOf(const Shape& s, BoxCorners& out);
  bool touches(const Shape& a, const Shape& b, double margin) const;
  // A cylinder standing on the surface with its axis at xy, and its bounding box.
  struct StandingCylinder {
    Eigen::Vector2d xy;
    btVector3 lo, hi;
  };
  StandingCylinder standingAt(const Eigen::Vector2d& xy) const;
  bool touchesCylinder(const Shape& s, const StandingCylinder& object, double margin) const;
  // The shapes of one link (a range of robot_shapes_) and the box around all of them, which the
  // checks test first: a link may be covered by dozens of small boxes, placed (placeShapes) only
  // when that box comes near something.
  struct LinkShapes {
    int begin = 0, end = 0;
    int link = -1;
    btVector3 local_center{0, 0, 0}, local_half{0, 0, 0};  // the shapes' bounding box, link frame
    btTransform pose = btTransform::getIdentity();         // the link's, at the last configuration
    btVector3 aabb_min{0, 0, 0}, aabb_max{0, 0, 0};
    mutable long placed_stamp = -1;
  };
  void placeShapes(const LinkShapes& link) const;
  bool touchesAny(const LinkShapes& link, const Shape& other, double margin) const;
  CellMask cellsTouchedBy(const Shape& s, double margin) const;

  const Scene& scene_;
  std::shared_ptr<const RobotModel> robot_;
  Kinematics kin_;
  mutable std::vector<Shape> robot_shapes_;  // placed lazily, a link at a time (placeShapes)
  std::vector<Shape> static_shapes_;
  Shape held_;
  bool has_held_ = false;
  std::vector<LinkShapes> link_shapes_;               // links with shapes, in chain order
  std::vector<std::pair<int, int>> self_link_pairs_;  // indices into link_shapes_
  std::vector<int> held_check_links_;                 // links the held object may hit
  std::vector<Eigen::Isometry3d> link_poses_;
  double chain_reach_ = 0.0;     // the chain's joint offsets summed
  double farthest_shape_ = 0.0;  // the farthest shape corner of any link from its link frame
  long config_stamp_ = 0;
  bool held_upright_ = false;
  // The box around every link's box and the held object's that reach the objects' height band
  // widened by kBandSlack, at the last configuration: an object outside it, by more than the
  // margin, is clear of all (clearOfObjects tests it first; most objects stand far from the arm).
  static constexpr double kBandSlack = 0.05;
  btVector3 band_min_, band_max_;
  mutable std::vector<Eigen::Vector2d> shadow_scratch_;
  mutable btVoronoiSimplexSolver simplex_;
  mutable btGjkEpaPenetrationDepthSolver epa_;
};

}  // namespace shelf
