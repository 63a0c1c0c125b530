#include "shelf_rearrangement/task/solution_validator.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "shelf_rearrangement/collision/held_object.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/util/interpolation.h"

namespace shelf {
namespace {

constexpr double kContinuityTolerance = 1e-6;     // rad, max-norm between consecutive pieces
constexpr double kGraspPositionTolerance = 2e-3;  // m, tool point vs the object's grasp point
constexpr double kGraspTiltTolerance = 0.02;      // rad, tool up axis vs world +z at grasp/release

btTransform toBt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& m = t.linear();
  return btTransform(btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)),
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

std::string fmt(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << std::fixed << v;
  return s.str();
}

// Exact box-against-upright-cylinder penetration, independent of CollisionWorld's code.
// The cylinder is {|xy - axis| <= r, z0 <= z <= z1}. Each of the box's 6 face polygons is clipped
// (Sutherland-Hodgman) to the slab z0 <= z <= z1; every vertex of the cut box B ∩ slab lies on
// a face, so the kept vertices, projected to xy, span the cut's planar shadow (a convex polygon,
// their hull). Interiors overlap iff the box's z range overlaps the slab's by more than kTouch
// and the axis lies strictly (by more than kTouch) within r of the shadow. Returns the signed
// planar depth: r - distance(axis, shadow) when the axis is outside the shadow, r + distance to
// its boundary inside; <= 0 (or -inf with no z overlap) means clear.
constexpr double kTouch = 1e-9;  // m: touching within this is clear

using Poly = std::vector<Eigen::Vector3d>;

// Keeps the part of `in` with sign * (z - plane) >= 0.
Poly clipZ(const Poly& in, double plane, double sign) {
  Poly out;
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % n];
    const double da = sign * (a.z() - plane), db = sign * (b.z() - plane);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      Eigen::Vector3d p = a + t * (b - a);
      p.z() = plane;
      out.push_back(p);
    }
  }
  return out;
}

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Convex hull, counter-clockwise, collinear points dropped (Andrew's monotone chain).
std::vector<Eigen::Vector2d> hull2(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double segmentDistance(const Eigen::Vector2d& c, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::min(1.0, std::max(0.0, (c - a).dot(ab) / l2)) : 0.0;
  return (a + t * ab - c).norm();
}

double boxIntoUprightCylinder(const Eigen::Isometry3d& box, const Eigen::Vector3d& half, const Eigen::Vector2d& axis,
                              double r, double z0, double z1) {
  const Eigen::Matrix3d& R = box.linear();
  const double hz = std::abs(R(2, 0)) * half.x() + std::abs(R(2, 1)) * half.y() + std::abs(R(2, 2)) * half.z();
  const double cz = box.translation().z();
  if (std::min(cz + hz, z1) - std::max(cz - hz, z0) <= kTouch) return -std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector2d> pts;
  for (int a = 0; a < 3; ++a)
    for (double s : {-1.0, 1.0}) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      Poly face;
      const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& uv : corners) {
        Eigen::Vector3d local = Eigen::Vector3d::Zero();
        local[a] = s * half[a];
        local[b] = uv[0] * half[b];
        local[c] = uv[1] * half[c];
        face.push_back(box * local);
      }
      face = clipZ(clipZ(face, z0, 1.0), z1, -1.0);
      for (const Eigen::Vector3d& v : face) pts.push_back(v.head<2>());
    }
  const std::vector<Eigen::Vector2d> h = hull2(pts);
  if (h.empty()) return -std::numeric_limits<double>::infinity();
  if (h.size() == 1) return r - (h[0] - axis).norm();
  double d = std::numeric_limits<double>::infinity();
  bool inside = h.size() >= 3;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d& a = h[i];
    const Eigen::Vector2d& b = h[(i + 1) % h.size()];
    d = std::min(d, segmentDistance(axis, a, b));
    if (cross2(a, b, axis) < 0) inside = false;
  }
  return inside ? r + d : r - d;
}

}  // namespace

// A Bullet collision world of its own: the robot's link primitives, the shelf boxes, one
// cylinder per object and the held cylinder. Shapes have no margin; only penetration counts.
class ReplayWorld {
 public:
  enum class Kind { Link, Static, Object, Held };

  ReplayWorld(const Scene& scene, const GraspSettings& grasp, std::shared_ptr<const RobotModel> robot, int objects)
      : scene_(scene),
        robot_(std::move(robot)),
        dispatcher_(&config_),
        world_(&dispatcher_, &broadphase_, &config_),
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
      e.object->setWorldTransform(toBt(t));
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
    // The held cylinder, its bottom kHeldClearance above the true bottom (as CollisionWorld).
    Entry& h = add(Kind::Held,
                   std::make_unique<btCylinderShapeZ>(btVector3(scene.object_radius, scene.object_radius,
                                                                scene.object_height / 2 - kHeldClearance / 2)),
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
  }

  ~ReplayWorld() {
    for (Entry& e : entries_) world_.removeCollisionObject(e.object.get());
  }

  int objects() const { return static_cast<int>(object_entry_.size()); }
  void setObject(int k, const Eigen::Vector2d& xy, bool present) {
    Entry& e = entries_[object_entry_.at(k)];
    e.active = present;
    e.pose = Eigen::Isometry3d::Identity();
    e.pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), scene_.objectCenterZ());
    e.object->setWorldTransform(toBt(e.pose));
  }
  void placeObjects(const Instance& inst, const Arrangement& a) {
    for (int k = 0; k < objects(); ++k) setObject(k, positionOf(scene_, inst, a, k), true);
  }
  void setHolding(bool holding) { entries_[held_entry_].active = holding; }
  Kinematics& kinematics() { return kin_; }

  // Empty when q is free of penetration, otherwise what penetrates what and by how much.
  std::string collision(const JointVector& q) {
    kin_.linkPosesReference(q, poses_);  // KDL's, not the planner's own product
    for (Entry& e : entries_) {
      if (e.kind == Kind::Link) e.pose = poses_[e.link] * e.local;
      if (e.kind == Kind::Held) e.pose = poses_.back() * held_.tool_T_object;
      if (e.kind == Kind::Link || e.kind == Kind::Held) e.object->setWorldTransform(toBt(e.pose));
    }
    world_.updateAabbs();
    for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
      const Entry& e = entries_[i];
      if (!e.active || (e.kind != Kind::Link && e.kind != Kind::Held)) continue;
      // Bullet's world query first (broadphase, then the dispatcher's closest-point GJK).
      Callback cb(*this, i);
      world_.contactTest(e.object.get(), cb);
      if (cb.hit) {
        // Margin-free GJK can flip the sign of a tiny separation (seen: boxes 0.07 mm apart
        // reported 0.07 mm deep); GJK/EPA's penetration query decides.
        double depth = -cb.depth;
        if (decide(e, entries_[cb.other], depth))
          return e.name + " penetrates " + entries_[cb.other].name + " by " + fmt(depth * 1000.0, 2) + " mm";
      }
      // Then the penetration query on every checked pair whose bounding boxes overlap:
      // contactTest misses some shallow penetrations (seen: 0.67 mm of a box into a cylinder).
      const btBroadphaseProxy* pa = e.object->getBroadphaseHandle();
      for (int j = 0; j < static_cast<int>(entries_.size()); ++j) {
        if (!checked(i, j)) continue;
        const Entry& f = entries_[j];
        const btBroadphaseProxy* pb = f.object->getBroadphaseHandle();
        if (!TestAabbAgainstAabb2(pa->m_aabbMin, pa->m_aabbMax, pb->m_aabbMin, pb->m_aabbMax)) continue;
        double depth = 0.0;
        if (decide(e, f, depth)) return e.name + " penetrates " + f.name + " by " + fmt(depth * 1000.0, 2) + " mm";
      }
    }
    return {};
  }

 private:
  struct Entry;
  enum class Verdict { Separated, Penetrating, Inside };

  // Whether a (a link or the held object) penetrates b; on penetration, depth is how deep.
  // Against an object (an upright cylinder) it is decided exactly, without Bullet: a link box by
  // boxIntoUprightCylinder, the held cylinder, when its axis is vertical within 1e-9 (as grasped
  // upright), as two circles whose height ranges overlap. Bullet's GJK/EPA (penetration()) keeps
  // the other pairs: boxes against the shelf and each other (it matches an exact separating-axis
  // oracle there, tests), the held cylinder against shelf and links, and the rare tilted held
  // cylinder against an object (grasps allow up to kGraspTiltTolerance of tilt): no exact
  // tilted-cylinder test is written, and a conservative bound would reject real plans.
  bool decide(const Entry& a, const Entry& b, double& depth) const {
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
        const double hz = scene_.object_height / 2 - kHeldClearance / 2;  // as the held shape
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
  // btGjkEpaSolver2::Penetration on the two margin-free shapes. Its GJK depends on the initial
  // search direction: for a box 0.47 mm into the 5 mm ceiling plate, some directions report
  // "separated" (Bullet's tolerances are not sub-millimetre on metre-long shapes). So several
  // directions are tried; penetrating when any finds the shapes overlapping (EPA's depth > 0,
  // written to depth) or GJK finds them overlapping and EPA fails (Inside, depth kept).
  Verdict penetration(const Entry& a, const Entry& b, double& depth) const {
    const btTransform& ta = a.object->getWorldTransform();
    const btTransform& tb = b.object->getWorldTransform();
    const btVector3 centres = tb.getOrigin() - ta.getOrigin();
    const btVector3 guesses[] = {centres, -centres, btVector3(1, 0, 0), btVector3(0, 1, 0), btVector3(0, 0, 1)};
    Verdict verdict = Verdict::Separated;
    for (const btVector3& g : guesses) {
      if (g.length2() < 1e-12) continue;
      btGjkEpaSolver2::sResults res;
      const bool ok = btGjkEpaSolver2::Penetration(static_cast<const btConvexShape*>(a.shape.get()), ta,
                                                   static_cast<const btConvexShape*>(b.shape.get()), tb, g, res);
      if (ok && res.distance < 0) {
        depth = -res.distance;
        return Verdict::Penetrating;
      }
      if (!ok && res.status == btGjkEpaSolver2::sResults::EPA_Failed) verdict = Verdict::Inside;
    }
    return verdict;
  }

  struct Entry {
    Kind kind;
    int link = -1, index = -1;
    bool active = true;
    std::string name;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btCollisionObject> object;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the world, as set in Bullet
    bool box = false;                                        // a link's box primitive
    Eigen::Vector3d half = Eigen::Vector3d::Zero();          // its half extents
  };

  // Which pairs are checked, asked from the side of a moving query entry (a link or the held
  // object); each link pair once.
  bool checked(int self, int other) const {
    if (other < 0 || other >= static_cast<int>(entries_.size()) || other == self) return false;
    const Entry& a = entries_[self];
    const Entry& b = entries_[other];
    if (!b.active) return false;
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

  struct Callback : btCollisionWorld::ContactResultCallback {
    Callback(const ReplayWorld& w, int self) : world(w), self(self) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      const auto* o = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      return world.checked(self, o->getUserIndex());
    }
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      const double d = cp.getDistance();
      if (d < 0.0 && (!hit || d < depth)) {
        hit = true;
        depth = d;
        const int ia = a->getCollisionObject()->getUserIndex(), ib = b->getCollisionObject()->getUserIndex();
        other = ia == self ? ib : ia;
      }
      return 0;
    }
    const ReplayWorld& world;
    int self;
    bool hit = false;
    int other = -1;
    double depth = 0.0;
  };

  Entry& add(Kind kind, std::unique_ptr<btConvexShape> shape, const std::string& name) {
    shape->setMargin(0.0);  // spheres keep their radius as margin (Bullet's definition)
    Entry e;
    e.kind = kind;
    e.name = name;
    e.object = std::make_unique<btCollisionObject>();
    e.object->setCollisionShape(shape.get());
    e.object->setUserIndex(static_cast<int>(entries_.size()));
    e.shape = std::move(shape);
    entries_.push_back(std::move(e));
    world_.addCollisionObject(entries_.back().object.get());
    return entries_.back();
  }

  const Scene& scene_;
  std::shared_ptr<const RobotModel> robot_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  Kinematics kin_;
  HeldObject held_;
  std::vector<Entry> entries_;  // reserved up front: btCollisionObject pointers stay put anyway
  std::vector<int> object_entry_;
  int held_entry_ = -1;
  std::vector<std::vector<char>> link_pairs_;
  std::vector<Eigen::Isometry3d> poses_;
};

IndependentCollisionCheck::IndependentCollisionCheck(const Scene& scene, const GraspSettings& grasp,
                                                     std::shared_ptr<const RobotModel> robot, int objects)
    : world_(std::make_unique<ReplayWorld>(scene, grasp, std::move(robot), objects)) {}
IndependentCollisionCheck::~IndependentCollisionCheck() = default;
void IndependentCollisionCheck::setObject(int k, const Eigen::Vector2d& xy, bool present) {
  world_->setObject(k, xy, present);
}
void IndependentCollisionCheck::setHolding(bool holding) { world_->setHolding(holding); }
std::string IndependentCollisionCheck::collision(const JointVector& q) { return world_->collision(q); }

namespace {

std::string where(int16_t w) { return w == Arrangement::kAtStart ? "its start" : "cell " + std::to_string(w); }

}  // namespace

ValidationReport validateSolution(const Scene& scene, const GraspSettings& grasp, const ValidatorSettings& validator,
                                  std::shared_ptr<const RobotModel> robot, const Instance& instance,
                                  const Solution& solution, const Deadline& stop) {
  ValidationReport rep;
  auto fail = [&rep](int m, int s, int w, const std::string& msg) {
    rep.valid = false;
    rep.motion = m;
    rep.segment = s;
    rep.waypoint = w;
    rep.message = msg;
    return rep;
  };
  const int n = instance.size();
  if (n > kMaxObjects) return fail(-1, -1, -1, "more than " + std::to_string(kMaxObjects) + " objects");
  for (int k = 0; k < n; ++k)
    if (instance.objects[k].goal_cell < 0 || instance.objects[k].goal_cell >= scene.grid.size())
      return fail(-1, -1, -1, "object " + std::to_string(k) + " has no goal cell");
  Arrangement cur = Arrangement::start(instance);
  const Arrangement goal = Arrangement::goal(instance);
  if (solution.motions.empty()) {
    if (cur != goal) return fail(-1, -1, -1, "empty solution, but the objects do not start at their goals");
    rep.message = "valid: nothing to move";
    return rep;
  }

  ReplayWorld world(scene, grasp, robot, n);
  Kinematics& kin = world.kinematics();
  const int dof = robot->dof();
  const double step = validator.step;
  const Eigen::Vector3d up_tool = grasp.tool_up_axis.normalized();
  // Whether the tool, at q, grasps an object standing at xy (the grasp rule).
  auto graspsAt = [&](const JointVector& q, const Eigen::Vector2d& xy, std::string& why) {
    const Eigen::Isometry3d t = kin.toolPose(q);
    const double dp = (t.translation() - Eigen::Vector3d(xy.x(), xy.y(), graspZ(scene, grasp))).norm();
    const double tilt = std::acos(std::min(1.0, std::max(-1.0, (t.linear() * up_tool).dot(Eigen::Vector3d::UnitZ()))));
    why = "tool point " + fmt(dp * 1000.0, 1) + " mm from the grasp point, tilted " + fmt(tilt, 3) + " rad";
    return dp <= kGraspPositionTolerance && tilt <= kGraspTiltTolerance;
  };

  JointVector prev = robot->home();
  long checks = 0, waypoints = 0;
  for (int m = 0; m < static_cast<int>(solution.motions.size()); ++m) {
    const Motion& mo = solution.motions[m];
    const std::string mname = "motion " + std::to_string(m);
    if (mo.object < 0 || mo.object >= n) return fail(m, -1, -1, mname + ": no object " + std::to_string(mo.object));
    const int k = mo.object;
    if (mo.from != cur.where[k])
      return fail(m, -1, -1,
                  mname + ": says object " + std::to_string(k) + " moves from " + where(mo.from) +
                      ", but it stands at " + where(cur.where[k]));
    if (mo.to < 0 || mo.to >= scene.grid.size()) return fail(m, -1, -1, mname + ": target is not a grid cell");
    if (mo.segments.empty()) return fail(m, -1, -1, mname + ": no trajectory");
    const Eigen::Vector2d from_xy = positionOf(scene, instance, cur, k);
    const Eigen::Vector2d to_xy = scene.grid.center(mo.to);
    for (int j = 0; j < n; ++j)
      if (j != k && (positionOf(scene, instance, cur, j) - to_xy).norm() < 2.0 * scene.object_radius - 1e-9)
        return fail(m, -1, -1,
                    mname + ": target cell " + std::to_string(mo.to) + " is occupied by object " + std::to_string(j));
    world.placeObjects(instance, cur);

    bool grasped = false, released = false;
    for (int s = 0; s < static_cast<int>(mo.segments.size()); ++s) {
      if (stop.expired()) return fail(m, s, -1, "stopped before the end");
      const TrajectorySegment& seg = mo.segments[s];
      const std::string sname = mname + " (object " + std::to_string(k) + ") segment " + std::to_string(s) + " (" +
                                kindName(seg.kind) + (seg.holding ? ", holding" : "") + ")";
      if (seg.waypoints.empty()) return fail(m, s, -1, sname + ": no waypoints");
      for (int w = 0; w < static_cast<int>(seg.waypoints.size()); ++w) {
        const JointVector& q = seg.waypoints[w];
        if (q.size() != dof) return fail(m, s, w, sname + " waypoint " + std::to_string(w) + ": wrong joint count");
        if (!q.allFinite()) return fail(m, s, w, sname + " waypoint " + std::to_string(w) + ": not finite");
        for (int j = 0; j < dof; ++j)
          if (q[j] < robot->lower()[j] - 1e-9 || q[j] > robot->upper()[j] + 1e-9)
            return fail(m, s, w,
                        sname + " waypoint " + std::to_string(w) + ": joint " + robot->jointNames()[j] + " = " +
                            fmt(q[j]) + " outside [" + fmt(robot->lower()[j]) + ", " + fmt(robot->upper()[j]) + "]");
      }
      const double jump = (seg.waypoints.front() - prev).cwiseAbs().maxCoeff();
      if (jump > kContinuityTolerance) {
        const std::string after = (m == 0 && s == 0) ? "the robot's home"
                                  : s == 0           ? "where motion " + std::to_string(m - 1) + " ended"
                                                     : "where segment " + std::to_string(s - 1) + " ended";
        return fail(m, s, 0, sname + ": does not start at " + after + " (jump of " + fmt(jump) + " rad)");
      }
      // Grasp where the object stands; release at the target cell.
      std::string why;
      if (seg.holding) {
        if (released) return fail(m, s, 0, sname + ": object grasped again after its release");
        if (!grasped && !graspsAt(seg.waypoints.front(), from_xy, why))
          return fail(m, s, 0, sname + ": holds the object but does not grasp it where it stands (" + why + ")");
        grasped = true;
      } else if (grasped && !released) {
        if (!graspsAt(seg.waypoints.front(), to_xy, why))
          return fail(m, s, 0,
                      sname + ": releases the object away from cell " + std::to_string(mo.to) + " (" + why + ")");
        released = true;
      }
      // The moved object is in the hand while held; otherwise it stands where it stood up to the
      // grasp and where it was put from the release on, checked like any other object. No link
      // pair is exempt, not even at the grasp and release configurations: the open gripper
      // clears the object there (the knuckles end 5 mm short of it, the pads 13 mm to each side).
      world.setHolding(seg.holding);
      world.setObject(k, released ? to_xy : from_xy, !seg.holding);

      // Replay: the first waypoint, then every piece at the validator step.
      std::string hit = world.collision(seg.waypoints.front());
      ++checks;
      if (!hit.empty()) return fail(m, s, 0, sname + " waypoint 0: " + hit);
      for (int w = 0; w + 1 < static_cast<int>(seg.waypoints.size()); ++w) {
        const JointVector& a = seg.waypoints[w];
        const JointVector& b = seg.waypoints[w + 1];
        const int pieces = interpolationSegments(a, b, step);
        for (int i = 1; i <= pieces; ++i) {
          const JointVector q = a + (b - a) * (static_cast<double>(i) / pieces);
          hit = world.collision(q);
          ++checks;
          if (!hit.empty()) {
            if (i == pieces) return fail(m, s, w + 1, sname + " waypoint " + std::to_string(w + 1) + ": " + hit);
            return fail(m, s, w,
                        sname + " between waypoints " + std::to_string(w) + " and " + std::to_string(w + 1) +
                            " (step " + std::to_string(i) + " of " + std::to_string(pieces) + "): " + hit);
          }
        }
      }
      waypoints += static_cast<long>(seg.waypoints.size());
      prev = seg.waypoints.back();
    }
    if (!grasped)
      return fail(m, -1, -1, mname + ": no holding segment, object " + std::to_string(k) + " is never grasped");
    if (!released) {
      std::string why;
      if (!graspsAt(prev, to_xy, why))
        return fail(m, static_cast<int>(mo.segments.size()) - 1, -1,
                    mname + ": ends holding the object away from cell " + std::to_string(mo.to) + " (" + why + ")");
    }
    cur.where[k] = mo.to;
  }
  if (cur != goal) {
    std::string diff;
    for (int k = 0; k < n; ++k)
      if (cur.where[k] != goal.where[k])
        diff += " object " + std::to_string(k) + " at " + where(cur.where[k]) + " (goal cell " +
                std::to_string(goal.where[k]) + ");";
    return fail(-1, -1, -1, "final arrangement is not the goal:" + diff);
  }
  rep.message = "valid: " + std::to_string(solution.motions.size()) + " motions, " + std::to_string(waypoints) +
                " waypoints, " + std::to_string(checks) + " configurations checked";
  return rep;
}

}  // namespace shelf
