#include "shelf_rearrangement/validation/replay_world.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "shelf_rearrangement/validation/planar_geometry.h"

namespace shelf {
namespace {

btTransform toBt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& m = t.linear();
  return btTransform(btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)),
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

}  // namespace

std::string formatFixed(double v, int precision) {
  std::ostringstream s;
  s.precision(precision);
  s << std::fixed << v;
  return s.str();
}

ReplayWorld::ReplayWorld(const Scene& scene, const GraspSettings& grasp, std::shared_ptr<const RobotModel> robot,
                         int objects)
    : scene_(scene),
      robot_(std::move(robot)),
      kin_(robot_, IkSettings()),  // forward kinematics only: the IK settings play no part
      held_(standardHeldObject(scene, grasp)) {
  const auto& links = robot_->links();
  for (std::size_t l = 0; l < links.size(); ++l)
    for (std::size_t p = 0; p < links[l].collision.size(); ++p) {
      const Primitive& prim = links[l].collision[p];
      std::unique_ptr<btConvexShape> shape;
      switch (prim.type) {
        case Primitive::Type::Box:
          shape = std::make_unique<btBoxShape>(btVector3(prim.dims.x() / 2, prim.dims.y() / 2, prim.dims.z() / 2));
          break;
        case Primitive::Type::Cylinder:
          shape = std::make_unique<btCylinderShapeZ>(btVector3(prim.dims.x(), prim.dims.x(), prim.dims.y() / 2));
          break;
        case Primitive::Type::Sphere: shape = std::make_unique<btSphereShape>(prim.dims.x()); break;
      }
      Entry& e = add(Kind::Link, std::move(shape),
                     links[l].name + (links[l].collision.size() > 1 ? "[" + std::to_string(p) + "]" : ""));
      e.link = static_cast<int>(l);
      e.local = prim.origin;
      e.box = prim.type == Primitive::Type::Box;
      e.half = prim.dims / 2;
    }
  for (const Box& b : scene.obstacles) {
    Entry& e =
        add(Kind::Static, std::make_unique<btBoxShape>(btVector3(b.size.x() / 2, b.size.y() / 2, b.size.z() / 2)),
            "shelf " + b.name);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = b.center;
    place(e, t);
    e.support = scene.isSupport(b);
  }
  for (int k = 0; k < objects; ++k) {
    Entry& e = add(Kind::Object,
                   std::make_unique<btCylinderShapeZ>(
                       btVector3(scene.object_radius, scene.object_radius, scene.object_height / 2)),
                   "object " + std::to_string(k));
    e.index = k;
    e.active = false;
    object_entry_.push_back(static_cast<int>(entries_.size()) - 1);
  }
  // The held cylinder, whole.
  Entry& h = add(
      Kind::Held,
      std::make_unique<btCylinderShapeZ>(btVector3(scene.object_radius, scene.object_radius, scene.object_height / 2)),
      "held object");
  h.active = false;
  held_entry_ = static_cast<int>(entries_.size()) - 1;

  // Link pairs: skipped on the same rigid body, one moving joint apart, or disabled.
  const int nl = static_cast<int>(links.size());
  std::vector<int> body(nl, 0);
  for (int i = 1; i < nl; ++i)
    body[i] = body[i - 1] + (robot_->chain().getSegment(i - 1).getJoint().getType() != KDL::Joint::None ? 1 : 0);
  link_pairs_.assign(nl, std::vector<char>(nl, 0));
  for (int a = 0; a < nl; ++a)
    for (int b = 0; b < nl; ++b) link_pairs_[a][b] = std::abs(body[a] - body[b]) > 1;
  for (const auto& p : robot_->disabledCollisionPairs()) {
    const int a = robot_->linkIndex(p.first), b = robot_->linkIndex(p.second);
    if (a >= 0 && b >= 0) link_pairs_[a][b] = link_pairs_[b][a] = 0;
  }
  // Each entry's partners, listed once: a state's check visits these alone, not every entry.
  const int n = static_cast<int>(entries_.size());
  partner_first_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      if (pairable(i, j)) partners_.push_back(j);
    partner_first_[static_cast<std::size_t>(i) + 1] = static_cast<int>(partners_.size());
  }
}

ReplayWorld::~ReplayWorld() = default;

void ReplayWorld::place(Entry& e, const Eigen::Isometry3d& pose) {
  e.pose = pose;
  e.transform = toBt(pose);
  e.shape->getAabb(e.transform, e.aabb_min, e.aabb_max);
}

void ReplayWorld::setObject(int k, const Eigen::Vector2d& xy, bool present) {
  Entry& e = entries_[object_entry_.at(k)];
  e.active = present;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), scene_.objectCenterZ());
  place(e, pose);
}

void ReplayWorld::placeObjects(const Instance& inst, const Arrangement& a) {
  for (int k = 0; k < objects(); ++k) setObject(k, positionOf(scene_, inst, a, k), true);
}

std::string ReplayWorld::collision(const JointVector& q) {
  kin_.linkPosesReference(q, poses_);  // KDL's, not the planner's own product
  for (Entry& e : entries_) {
    if (e.kind == Kind::Link) place(e, poses_[e.link] * e.local);
    if (e.kind == Kind::Held) place(e, poses_.back() * held_.tool_T_object);
  }
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
    const Entry& e = entries_[i];
    if (!e.active) continue;
    // The decision on every checked pair whose bounding boxes overlap: shapes whose boxes are
    // apart are apart. Bullet's contactTest is not asked: it misses shallow penetrations (seen:
    // 0.67 mm of a box into a cylinder) and its margin-free GJK flips the sign of tiny
    // separations (boxes 0.07 mm apart reported 0.07 mm deep).
    for (int p = partner_first_[static_cast<std::size_t>(i)]; p < partner_first_[static_cast<std::size_t>(i) + 1];
         ++p) {
      const int j = partners_[static_cast<std::size_t>(p)];
      const Entry& f = entries_[j];
      // Absent objects, and the support under the held object while it stands there.
      if (!f.active || (e.kind == Kind::Held && f.support && held_on_support_)) continue;
      if (!TestAabbAgainstAabb2(e.aabb_min, e.aabb_max, f.aabb_min, f.aabb_max)) continue;
      double depth = 0.0;
      if (decide(e, f, depth))
        return e.name + " penetrates " + f.name + " by " + formatFixed(depth * 1000.0, 2) + " mm";
    }
  }
  return {};
}

bool ReplayWorld::decide(const Entry& a, const Entry& b, double& depth) const {
  if (b.kind == Kind::Object) {
    const Eigen::Vector2d axis = b.pose.translation().head<2>();
    const double r = scene_.object_radius;
    const double z0 = b.pose.translation().z() - scene_.object_height / 2;
    const double z1 = b.pose.translation().z() + scene_.object_height / 2;
    if (a.kind == Kind::Link && a.box) {
      const double d = boxIntoUprightCylinder(a.pose, a.half, axis, r, z0, z1);
      if (d <= kTouch) return false;
      depth = d;
      return true;
    }
    const Eigen::Vector3d up = a.pose.linear().col(2);
    if (a.kind == Kind::Held && std::abs(up.x()) <= 1e-9 && std::abs(up.y()) <= 1e-9) {
      const double hz = scene_.object_height / 2;
      const double cz = a.pose.translation().z();
      if (std::min(cz + hz, z1) - std::max(cz - hz, z0) <= kTouch) return false;
      const double d = 2 * r - (a.pose.translation().head<2>() - axis).norm();
      if (d <= kTouch) return false;
      depth = d;
      return true;
    }
  }
  return penetration(a, b, depth) != Verdict::Separated;
}

ReplayWorld::Verdict ReplayWorld::penetration(const Entry& a, const Entry& b, double& depth) const {
  const btTransform& ta = a.transform;
  const btTransform& tb = b.transform;
  const btVector3 centres = tb.getOrigin() - ta.getOrigin();
  // A pair a millimetre or more apart is settled by one distance query (GJK is exact away from
  // contact); the penetration queries from several starting directions, which resolve contacts
  // and shallow overlaps, are for the pairs closer than that.
  constexpr double kClearlyApart = 1e-3;
  btGjkEpaSolver2::sResults apart;
  if (centres.length2() >= 1e-12 && btGjkEpaSolver2::Distance(a.shape.get(), ta, b.shape.get(), tb, centres, apart) &&
      apart.distance > kClearlyApart)
    return Verdict::Separated;
  const btVector3 guesses[] = {centres, -centres, btVector3(1, 0, 0), btVector3(0, 1, 0), btVector3(0, 0, 1)};
  Verdict verdict = Verdict::Separated;
  for (const btVector3& g : guesses) {
    if (g.length2() < 1e-12) continue;
    btGjkEpaSolver2::sResults res;
    const bool ok = btGjkEpaSolver2::Penetration(a.shape.get(), ta, b.shape.get(), tb, g, res);
    if (ok && res.distance < 0) {
      depth = -res.distance;
      return Verdict::Penetrating;
    }
    if (!ok && res.status == btGjkEpaSolver2::sResults::EPA_Failed) verdict = Verdict::Inside;
  }
  return verdict;
}

bool ReplayWorld::pairable(int self, int other) const {
  if (other == self) return false;
  const Entry& a = entries_[self];
  const Entry& b = entries_[other];
  if (a.kind == Kind::Link) {
    if (b.kind == Kind::Static || b.kind == Kind::Object) return true;
    if (b.kind == Kind::Link) return other > self && link_pairs_[a.link][b.link];
    return false;  // the held object is checked from its own side
  }
  if (a.kind == Kind::Held) {
    if (b.kind == Kind::Static || b.kind == Kind::Object) return true;
    if (b.kind == Kind::Link) return !robot_->links()[b.link].rigid_with_tool;
  }
  return false;
}

ReplayWorld::Entry& ReplayWorld::add(Kind kind, std::unique_ptr<btConvexShape> shape, const std::string& name) {
  shape->setMargin(0.0);  // spheres keep their radius as margin (Bullet's definition)
  Entry e;
  e.kind = kind;
  e.name = name;
  e.shape = std::move(shape);
  entries_.push_back(std::move(e));
  return entries_.back();
}

}  // namespace shelf
