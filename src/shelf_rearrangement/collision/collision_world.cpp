#include "shelf_rearrangement/collision/collision_world.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>

#include <algorithm>
#include <cmath>

namespace shelf {
namespace {

// Bullet rounds convex shapes by their collision margin; a small one keeps boxes and cylinders
// within half a millimetre of their true size while GJK stays robust.
constexpr btScalar kShapeMargin = 0.0005;

btTransform toBt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& m = t.linear();
  return btTransform(btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)),
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

std::unique_ptr<btConvexShape> makeShape(const Primitive& p) {
  std::unique_ptr<btConvexShape> s;
  switch (p.type) {
    case Primitive::Type::Box:
      s = std::make_unique<btBoxShape>(btVector3(p.dims.x() / 2, p.dims.y() / 2, p.dims.z() / 2));
      break;
    case Primitive::Type::Cylinder:
      s = std::make_unique<btCylinderShapeZ>(btVector3(p.dims.x(), p.dims.x(), p.dims.y() / 2));
      break;
    case Primitive::Type::Sphere: return std::make_unique<btSphereShape>(p.dims.x());
  }
  s->setMargin(kShapeMargin);
  return s;
}

// Links connected by fixed joints form one rigid body; bodies are numbered from the base.
std::vector<int> rigidBodyOf(const RobotModel& robot) {
  std::vector<int> body(robot.links().size(), 0);
  for (std::size_t i = 1; i < body.size(); ++i) {
    const bool moving = robot.chain().getSegment(i - 1).getJoint().getType() != KDL::Joint::None;
    body[i] = body[i - 1] + (moving ? 1 : 0);
  }
  return body;
}

// Separating-axis test of two oriented boxes (15 axes). True when some axis separates them by
// more than `margin`, which proves their distance exceeds it; false otherwise (touching, or
// within the margin up to the corner rounding the test ignores, which errs on the safe side).
bool boxesSeparated(const btTransform& ta, const btVector3& ha, const btTransform& tb, const btVector3& hb,
                    btScalar margin) {
  const btMatrix3x3& A = ta.getBasis();
  const btMatrix3x3& B = tb.getBasis();
  const btVector3 d = tb.getOrigin() - ta.getOrigin();
  btScalar R[3][3], AR[3][3], t[3];
  for (int i = 0; i < 3; ++i) {
    const btVector3 ai = A.getColumn(i);
    for (int j = 0; j < 3; ++j) {
      R[i][j] = ai.dot(B.getColumn(j));
      AR[i][j] = std::abs(R[i][j]) + btScalar(1e-6);
    }
    t[i] = ai.dot(d);
  }
  for (int i = 0; i < 3; ++i) {
    const btScalar rb = hb[0] * AR[i][0] + hb[1] * AR[i][1] + hb[2] * AR[i][2];
    if (std::abs(t[i]) > ha[i] + rb + margin) return true;
  }
  for (int j = 0; j < 3; ++j) {
    const btScalar ra = ha[0] * AR[0][j] + ha[1] * AR[1][j] + ha[2] * AR[2][j];
    const btScalar tj = t[0] * R[0][j] + t[1] * R[1][j] + t[2] * R[2][j];
    if (std::abs(tj) > ra + hb[j] + margin) return true;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const btScalar ra = ha[i1] * AR[i2][j] + ha[i2] * AR[i1][j];
      const btScalar rb = hb[j1] * AR[i][j2] + hb[j2] * AR[i][j1];
      const btScalar tl = t[i2] * R[i1][j] - t[i1] * R[i2][j];
      if (std::abs(tl) > ra + rb + margin) return true;
    }
  }
  return false;
}

// The axis-aligned box around a box of half-extents `half` at pose t (what Bullet's
// btBoxShape::getAabb gives, without the virtual call).
void boxAabb(const btTransform& t, const btVector3& half, btVector3& lo, btVector3& hi) {
  const btMatrix3x3 a = t.getBasis().absolute();
  const btVector3 extent(a[0].dot(half), a[1].dot(half), a[2].dot(half));
  lo = t.getOrigin() - extent;
  hi = t.getOrigin() + extent;
}

// Axis-aligned boxes closer than `margin` (or overlapping).
bool boxesOverlap(const btVector3& lo_a, const btVector3& hi_a, const btVector3& lo_b, const btVector3& hi_b,
                  double margin) {
  const btScalar m = static_cast<btScalar>(margin);
  return lo_a.x() <= hi_b.x() + m && hi_a.x() + m >= lo_b.x() && lo_a.y() <= hi_b.y() + m && hi_a.y() + m >= lo_b.y() &&
         lo_a.z() <= hi_b.z() + m && hi_a.z() + m >= lo_b.z();
}

}  // namespace

CollisionWorld::CollisionWorld(const Scene& scene, std::shared_ptr<const RobotModel> robot, const IkSettings& ik)
    : scene_(scene), robot_(std::move(robot)), kin_(robot_, ik) {
  const auto& links = robot_->links();
  for (std::size_t l = 0; l < links.size(); ++l)
    for (const Primitive& p : links[l].collision) {
      Shape s;
      s.shape = makeShape(p);
      s.is_box = p.type == Primitive::Type::Box;
      if (p.type == Primitive::Type::Box) s.half_extents = btVector3(p.dims.x() / 2, p.dims.y() / 2, p.dims.z() / 2);
      if (p.type == Primitive::Type::Cylinder) s.half_extents = btVector3(p.dims.x(), p.dims.x(), p.dims.y() / 2);
      if (p.type == Primitive::Type::Sphere) s.half_extents = btVector3(p.dims.x(), p.dims.x(), p.dims.x());
      s.link = static_cast<int>(l);
      s.local = toBt(p.origin);
      robot_shapes_.push_back(std::move(s));
    }
  for (const Box& b : scene.obstacles) {
    Shape s;
    Primitive p;
    p.dims = b.size;
    s.shape = makeShape(p);
    s.is_box = true;
    s.half_extents = btVector3(b.size.x() / 2, b.size.y() / 2, b.size.z() / 2);
    s.world = btTransform(btMatrix3x3::getIdentity(), btVector3(b.center.x(), b.center.y(), b.center.z()));
    s.shape->getAabb(s.world, s.aabb_min, s.aabb_max);
    s.support = scene.isSupport(b);
    static_shapes_.push_back(std::move(s));
  }
  const btVector3 held_half(scene.object_radius, scene.object_radius, scene.object_height / 2);
  held_.shape = std::make_unique<btCylinderShapeZ>(held_half);
  held_.shape->setMargin(kShapeMargin);
  held_.half_extents = held_half;
  // Against the shelf and the arm the held cylinder counts as its bounding box (the box test is
  // exact and conservative; Bullet's GJK misjudged some box-cylinder contacts).
  held_.is_box = true;

  // Reach (reachBound): the chain's joint offsets, the farthest shape corner of any link.
  for (std::size_t i = 0; i < robot_->chain().getNrOfSegments(); ++i)
    chain_reach_ += robot_->chain().getSegment(i).getFrameToTip().p.Norm();
  for (const Shape& s : robot_shapes_)
    farthest_shape_ =
        std::max(farthest_shape_, static_cast<double>(s.local.getOrigin().length() + s.half_extents.length()));

  const std::vector<int> body = rigidBodyOf(*robot_);
  auto disabled = [&](int a, int b) {
    for (const auto& p : robot_->disabledCollisionPairs()) {
      const int la = robot_->linkIndex(p.first), lb = robot_->linkIndex(p.second);
      if ((la == a && lb == b) || (la == b && lb == a)) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < robot_shapes_.size(); ++i) {
    const Shape& s = robot_shapes_[i];
    if (link_shapes_.empty() || link_shapes_.back().link != s.link)
      link_shapes_.push_back({static_cast<int>(i), static_cast<int>(i), s.link});
    link_shapes_.back().end = static_cast<int>(i) + 1;
  }
  for (LinkShapes& l : link_shapes_) {
    btVector3 lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT), hi = -lo;
    for (int i = l.begin; i < l.end; ++i) {
      btVector3 shape_lo, shape_hi;
      boxAabb(robot_shapes_[i].local, robot_shapes_[i].half_extents, shape_lo, shape_hi);
      lo.setMin(shape_lo);
      hi.setMax(shape_hi);
    }
    l.local_center = (lo + hi) / 2;
    l.local_half = (hi - lo) / 2;
  }
  for (std::size_t a = 0; a < link_shapes_.size(); ++a) {
    const int la = link_shapes_[a].link;
    if (!links[la].rigid_with_tool) held_check_links_.push_back(static_cast<int>(a));
    for (std::size_t b = a + 1; b < link_shapes_.size(); ++b) {
      const int lb = link_shapes_[b].link;
      if (std::abs(body[la] - body[lb]) <= 1 || disabled(la, lb)) continue;
      self_link_pairs_.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
  }
  link_poses_.reserve(links.size());
  setConfiguration(robot_->home());
}

double CollisionWorld::reachBound(const HeldObject& held) const {
  const double held_reach = held.tool_T_object.translation().norm() +
                            std::hypot(scene_.object_radius * std::sqrt(2.0), scene_.object_height / 2);
  return chain_reach_ + std::max(farthest_shape_, held_reach);
}

void CollisionWorld::setConfiguration(const JointVector& q, const HeldObject* held) {
  ++config_stamp_;
  kin_.linkPoses(q, link_poses_);
  for (LinkShapes& l : link_shapes_) {
    l.pose = toBt(link_poses_[l.link]);
    boxAabb(btTransform(l.pose.getBasis(), l.pose * l.local_center), l.local_half, l.aabb_min, l.aabb_max);
  }
  has_held_ = held != nullptr;
  if (has_held_) {
    held_.world = toBt(link_poses_.back() * held->tool_T_object);
    held_.shape->getAabb(held_.world, held_.aabb_min, held_.aabb_max);
    held_upright_ = held_.world.getBasis().getColumn(2).z() > 1.0 - 1e-9;
  }
  // Empty until a shape widens it (min above max): every object then lies outside.
  band_min_.setValue(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
  band_max_ = -band_min_;
  const double band_lo = scene_.surface_z - kBandSlack, band_hi = scene_.surface_z + scene_.object_height + kBandSlack;
  auto widen = [&](const btVector3& lo, const btVector3& hi) {
    if (hi.z() < band_lo || lo.z() > band_hi) return;
    band_min_.setMin(lo);
    band_max_.setMax(hi);
  };
  for (const LinkShapes& l : link_shapes_) widen(l.aabb_min, l.aabb_max);
  if (has_held_) widen(held_.aabb_min, held_.aabb_max);
}

void CollisionWorld::placeShapes(const LinkShapes& l) const {
  if (l.placed_stamp == config_stamp_) return;
  l.placed_stamp = config_stamp_;
  for (int i = l.begin; i < l.end; ++i) {
    Shape& s = robot_shapes_[i];
    s.world = l.pose * s.local;
    if (s.is_box)
      boxAabb(s.world, s.half_extents, s.aabb_min, s.aabb_max);
    else
      s.shape->getAabb(s.world, s.aabb_min, s.aabb_max);
  }
}

void CollisionWorld::cornersOf(const Shape& s, BoxCorners& out) {
  for (int k = 0; k < 8; ++k) {
    const btVector3 local((k & 1 ? 1 : -1) * s.half_extents.x(), (k & 2 ? 1 : -1) * s.half_extents.y(),
                          (k & 4 ? 1 : -1) * s.half_extents.z());
    const btVector3 w = s.world * local;
    out[k] = Eigen::Vector3d(w.x(), w.y(), w.z());
  }
}

const std::vector<Eigen::Vector2d>& CollisionWorld::shadowOf(const Shape& s, double margin) const {
  if (s.shadow_stamp == config_stamp_ && s.shadow_margin == margin) return s.shadow;
  BoxCorners corners;
  cornersOf(s, corners);
  slabShadow(corners.data(), 8, scene_.surface_z - margin, scene_.surface_z + scene_.object_height + margin,
             shadow_scratch_, s.shadow);
  s.shadow_stamp = config_stamp_;
  s.shadow_margin = margin;
  return s.shadow;
}

bool CollisionWorld::touchesAny(const LinkShapes& link, const Shape& other, double margin) const {
  if (!boxesOverlap(link.aabb_min, link.aabb_max, other.aabb_min, other.aabb_max, margin)) return false;
  placeShapes(link);
  for (int i = link.begin; i < link.end; ++i)
    if (touches(robot_shapes_[i], other, margin)) return true;
  return false;
}

bool CollisionWorld::touches(const Shape& a, const Shape& b, double margin) const {
  if (!boxesOverlap(a.aabb_min, a.aabb_max, b.aabb_min, b.aabb_max, margin)) return false;
  if (a.is_box && b.is_box) return !boxesSeparated(a.world, a.half_extents, b.world, b.half_extents, margin);
  btGjkPairDetector detector(a.shape.get(), b.shape.get(), &simplex_, &epa_);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = a.world;
  input.m_transformB = b.world;
  btPointCollector result;
  detector.getClosestPoints(input, result, nullptr);
  return result.m_hasResult && result.m_distance < margin;
}

CollisionWorld::StandingCylinder CollisionWorld::standingAt(const Eigen::Vector2d& xy) const {
  const btScalar r = static_cast<btScalar>(scene_.object_radius);
  return {xy, btVector3(xy.x() - r, xy.y() - r, scene_.surface_z),
          btVector3(xy.x() + r, xy.y() + r, scene_.surface_z + scene_.object_height)};
}

bool CollisionWorld::touchesCylinder(const Shape& s, const StandingCylinder& object, double margin) const {
  if (!boxesOverlap(s.aabb_min, s.aabb_max, object.lo, object.hi, margin)) return false;
  if (&s == &held_ && held_upright_) {  // two upright cylinders; the z ranges overlap (AABB test)
    const btVector3& c = s.world.getOrigin();
    return std::hypot(c.x() - object.xy.x(), c.y() - object.xy.y()) < 2.0 * scene_.object_radius + margin;
  }
  const std::vector<Eigen::Vector2d>& shadow = shadowOf(s, margin);
  return !shadow.empty() && distanceToPolygon(object.xy, shadow) < scene_.object_radius + margin;
}

bool CollisionWorld::robotValid(double margin) const {
  for (const LinkShapes& l : link_shapes_)
    for (const Shape& s : static_shapes_)
      if (touchesAny(l, s, margin)) return false;
  for (const auto& [a, b] : self_link_pairs_) {
    const LinkShapes &la = link_shapes_[a], &lb = link_shapes_[b];
    if (!boxesOverlap(la.aabb_min, la.aabb_max, lb.aabb_min, lb.aabb_max, margin)) continue;
    placeShapes(lb);
    for (int j = lb.begin; j < lb.end; ++j)
      if (touchesAny(la, robot_shapes_[j], margin)) return false;
  }
  return true;
}

double CollisionWorld::heldTilt() const {
  return has_held_ ? std::acos(std::min(btScalar(1), std::max(btScalar(-1), held_.world.getBasis().getColumn(2).z())))
                   : 0.0;
}

bool CollisionWorld::heldValid(double margin, double max_tilt, bool on_support) const {
  if (!has_held_) return true;
  if (heldTilt() > max_tilt) return false;
  for (const Shape& s : static_shapes_) {
    if (on_support && s.support) {
      // The held box raised by the depth allowed, then touching counts: a negative margin
      // would not do, as the separating-axis test's degenerate edge axes (parallel box axes)
      // would then separate boxes that overlap.
      btTransform raised = held_.world;
      raised.getOrigin().setZ(raised.getOrigin().z() + kin_.settings().position_tolerance);
      if (!boxesSeparated(raised, held_.half_extents, s.world, s.half_extents, 0.0)) return false;
    } else if (touches(held_, s, margin)) {
      return false;
    }
  }
  for (int l : held_check_links_)
    if (touchesAny(link_shapes_[l], held_, margin)) return false;
  return true;
}

bool CollisionWorld::clearOfObjects(const Eigen::Vector2d* objects, int count, double margin) const {
  const bool banded = margin <= kBandSlack;
  const double reach = scene_.object_radius + margin;
  for (int k = 0; k < count; ++k) {
    if (banded && (objects[k].x() + reach < band_min_.x() || objects[k].x() - reach > band_max_.x() ||
                   objects[k].y() + reach < band_min_.y() || objects[k].y() - reach > band_max_.y()))
      continue;
    const StandingCylinder object = standingAt(objects[k]);
    for (const LinkShapes& l : link_shapes_) {
      if (!boxesOverlap(l.aabb_min, l.aabb_max, object.lo, object.hi, margin)) continue;
      placeShapes(l);
      for (int i = l.begin; i < l.end; ++i)
        if (touchesCylinder(robot_shapes_[i], object, margin)) return false;
    }
    if (has_held_ && touchesCylinder(held_, object, margin)) return false;
  }
  return true;
}

CellMask CollisionWorld::cellsTouchedBy(const Shape& s, double margin) const {
  CellMask mask;
  const double top = scene_.surface_z + scene_.object_height;
  if (s.aabb_max.z() + margin < scene_.surface_z || s.aabb_min.z() - margin > top) return mask;
  const CellGrid& g = scene_.grid;
  const double reach = scene_.object_radius + margin;
  // Rows and columns whose cylinders can reach the shape's box.
  const int row_lo = std::max(0, static_cast<int>(std::ceil((s.aabb_min.x() - reach - g.origin().x()) / g.step())));
  const int row_hi =
      std::min(g.rows() - 1, static_cast<int>(std::floor((s.aabb_max.x() + reach - g.origin().x()) / g.step())));
  const int col_lo = std::max(0, static_cast<int>(std::ceil((s.aabb_min.y() - reach - g.origin().y()) / g.step())));
  const int col_hi =
      std::min(g.cols() - 1, static_cast<int>(std::floor((s.aabb_max.y() + reach - g.origin().y()) / g.step())));
  for (int row = row_lo; row <= row_hi; ++row)
    for (int col = col_lo; col <= col_hi; ++col) {
      const int cell = g.index(row, col);
      if (touchesCylinder(s, standingAt(g.center(cell)), margin)) mask.set(cell);
    }
  return mask;
}

void CollisionWorld::boxCorners(std::vector<BoxCorners>& robot, BoxCorners& held) const {
  for (const LinkShapes& l : link_shapes_) placeShapes(l);
  robot.resize(robot_shapes_.size());
  for (std::size_t i = 0; i < robot_shapes_.size(); ++i) cornersOf(robot_shapes_[i], robot[i]);
  if (has_held_) cornersOf(held_, held);
}

CellMask CollisionWorld::armCells(double margin) const {
  CellMask mask;
  for (const LinkShapes& l : link_shapes_) {
    placeShapes(l);
    for (int i = l.begin; i < l.end; ++i) mask |= cellsTouchedBy(robot_shapes_[i], margin);
  }
  return mask;
}

CellMask CollisionWorld::heldCells(double margin) const {
  return has_held_ ? cellsTouchedBy(held_, margin) : CellMask();
}

}  // namespace shelf
