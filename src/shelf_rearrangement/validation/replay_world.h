#pragma once
#include <btBulletCollisionCommon.h>

#include <memory>
#include <string>
#include <vector>

#include "shelf_rearrangement/collision/held_object.h"  // the held object's pose only
#include "shelf_rearrangement/grasps/grasp_settings.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/scene/instance.h"

namespace shelf {

// The validator's replay world: Bullet shapes of its own for the robot's link primitives, the
// shelf boxes, one cylinder per object and the held cylinder, paired by their bounding boxes and
// decided by exact tests or Bullet's GJK/EPA (decide). Shapes have no margin; only penetration
// counts. It shares no collision code with the planner's
// CollisionWorld on purpose (only the held object's pose, which defines the grasp rather than a
// check), so that the two check each other.
class ReplayWorld {
 public:
  enum class Kind { Link, Static, Object, Held };

  ReplayWorld(const Scene& scene, const GraspSettings& grasp, std::shared_ptr<const RobotModel> robot, int objects);
  ~ReplayWorld();
  ReplayWorld(const ReplayWorld&) = delete;
  ReplayWorld& operator=(const ReplayWorld&) = delete;

  int objects() const { return static_cast<int>(object_entry_.size()); }
  void setObject(int k, const Eigen::Vector2d& xy, bool present);
  void placeObjects(const Instance& inst, const Arrangement& a);
  void setHolding(bool holding) { entries_[held_entry_].active = holding; }
  // At the grasp and release configurations the held object stands on the shelf box under it
  // (the support, whose top is the surface): that pair alone is not checked while this is set.
  void setHeldOnSupport(bool on_support) { held_on_support_ = on_support; }
  Kinematics& kinematics() { return kin_; }

  // Empty when q is free of penetration, otherwise what penetrates what and by how much.
  std::string collision(const JointVector& q);

 private:
  enum class Verdict { Separated, Penetrating, Inside };
  struct Entry {
    Kind kind;
    int link = -1, index = -1;
    bool active = true;
    std::string name;
    std::unique_ptr<btConvexShape> shape;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the world
    btTransform transform = btTransform::getIdentity();      // the same for Bullet
    btVector3 aabb_min{0, 0, 0}, aabb_max{0, 0, 0};          // the shape's box there (Bullet's getAabb)
    bool box = false;                                        // a link's box primitive
    bool support = false;                                    // a shelf box whose top is the surface
    Eigen::Vector3d half = Eigen::Vector3d::Zero();          // its half extents
  };

  // Whether a (a link or the held object) penetrates b; on penetration, depth is how deep.
  // Against an object (an upright cylinder) it is decided exactly, without Bullet: a link box by
  // boxIntoUprightCylinder, the held cylinder, when its axis is vertical within 1e-9 (as grasped
  // upright), as two circles whose height ranges overlap. Bullet's GJK/EPA (penetration()) keeps
  // the other pairs: boxes against the shelf and each other (it matches an exact separating-axis
  // oracle there, tests), the held cylinder against shelf and links, and the rare tilted held
  // cylinder against an object (grasps allow up to kGraspTiltTolerance of tilt): no exact
  // tilted-cylinder test is written, and a conservative bound would reject real plans.
  bool decide(const Entry& a, const Entry& b, double& depth) const;
  // btGjkEpaSolver2::Penetration on the two margin-free shapes. Its GJK depends on the initial
  // search direction: for a box 0.47 mm into the 5 mm ceiling plate, some directions report
  // "separated" (Bullet's tolerances are not sub-millimetre on metre-long shapes). So several
  // directions are tried; penetrating when any finds the shapes overlapping (EPA's depth > 0,
  // written to depth) or GJK finds them overlapping and EPA fails (Inside, depth kept).
  Verdict penetration(const Entry& a, const Entry& b, double& depth) const;
  // Which pairs are checked, asked from the side of a moving query entry (a link or the held
  // object); each link pair once. An absent object, and the support under the held object while
  // it stands there (setHeldOnSupport), are skipped as each state is checked.
  bool pairable(int self, int other) const;

  Entry& add(Kind kind, std::unique_ptr<btConvexShape> shape, const std::string& name);
  // Sets e's pose, and its bounding box there.
  static void place(Entry& e, const Eigen::Isometry3d& pose);

  const Scene& scene_;
  std::shared_ptr<const RobotModel> robot_;
  Kinematics kin_;
  HeldObject held_;
  std::vector<Entry> entries_;
  std::vector<int> object_entry_;
  int held_entry_ = -1;
  bool held_on_support_ = false;
  std::vector<std::vector<char>> link_pairs_;
  // The entries each entry is checked against (pairable): partners_[partner_first_[i] ..
  // partner_first_[i + 1]).
  std::vector<int> partner_first_, partners_;
  std::vector<Eigen::Isometry3d> poses_;
};

// Fixed-point text of v with `precision` decimals, for the validator's messages.
std::string formatFixed(double v, int precision = 4);

}  // namespace shelf
