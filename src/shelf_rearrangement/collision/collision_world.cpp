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
    const int li = robot_shapes_[i].link;
    if (!links[li].rigid_with_tool) held_check_shapes_.push_back(static_cast<int>(i));
    for (std::size_t j = i + 1; j < robot_shapes_.size(); ++j) {
      const int lj = robot_shapes_[j].link;
      if (std::abs(body[li] - body[lj]) <= 1 || disabled(li, lj)) continue;
      self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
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
  for (Shape& s : robot_shapes_) {
    s.world = toBt(link_poses_[s.link]) * s.local;
    s.shape->getAabb(s.world, s.aabb_min, s.aabb_max);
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
  auto widen = [&](const Shape& s) {
    if (s.aabb_max.z() < band_lo || s.aabb_min.z() > band_hi) return;
    band_min_.setMin(s.aabb_min);
    band_max_.setMax(s.aabb_max);
  };
  for (const Shape& s : robot_shapes_) widen(s);
  if (has_held_) widen(held_);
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

bool CollisionWorld::aabbOverlap(const Shape& s, const btVector3& lo, const btVector3& hi, double margin) const {
  const btScalar m = static_cast<btScalar>(margin);
  return s.aabb_min.x() <= hi.x() + m && s.aabb_max.x() + m >= lo.x() && s.aabb_min.y() <= hi.y() + m &&
         s.aabb_max.y() + m >= lo.y() && s.aabb_min.z() <= hi.z() + m && s.aabb_max.z() + m >= lo.z();
}

bool CollisionWorld::touches(const Shape& a, const Shape& b, double margin) const {
  if (!aabbOverlap(a, b.aabb_min, b.aabb_max, margin)) return false;
  if (a.is_box && b.is_box) return !boxesSeparated(a.world, a.half_extents, b.world, b.half_extents, margin);
  btGjkPairDetector detector(a.shape.get(), b.shape.get(), &simplex_, &epa_);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = a.world;
  input.m_transformB = b.world;
  btPointCollector result;
  detector.getClosestPoints(input, result, nullptr);
  return result.m_hasResult && result.m_distance < margin;
}

bool CollisionWorld::touchesCylinderAt(const Shape& s, const Eigen::Vector2d& xy, double margin) const {
  const btScalar r = static_cast<btScalar>(scene_.object_radius);
  const btVector3 lo(xy.x() - r, xy.y() - r, scene_.surface_z);
  const btVector3 hi(xy.x() + r, xy.y() + r, scene_.surface_z + scene_.object_height);
  if (!aabbOverlap(s, lo, hi, margin)) return false;
  if (&s == &held_ && held_upright_) {  // two upright cylinders; the z ranges overlap (AABB test)
    const btVector3& c = s.world.getOrigin();
    return std::hypot(c.x() - xy.x(), c.y() - xy.y()) < 2.0 * scene_.object_radius + margin;
  }
  const std::vector<Eigen::Vector2d>& shadow = shadowOf(s, margin);
  return !shadow.empty() && distanceToPolygon(xy, shadow) < scene_.object_radius + margin;
}

bool CollisionWorld::robotValid(double margin) const {
  for (const Shape& r : robot_shapes_)
    for (const Shape& s : static_shapes_)
      if (touches(r, s, margin)) return false;
  for (const auto& [i, j] : self_pairs_)
    if (touches(robot_shapes_[i], robot_shapes_[j], margin)) return false;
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
  for (int i : held_check_shapes_)
    if (touches(held_, robot_shapes_[i], margin)) return false;
  return true;
}

bool CollisionWorld::clearOfObjects(const Eigen::Vector2d* objects, int count, double margin) const {
  const bool banded = margin <= kBandSlack;
  const double reach = scene_.object_radius + margin;
  for (int k = 0; k < count; ++k) {
    if (banded && (objects[k].x() + reach < band_min_.x() || objects[k].x() - reach > band_max_.x() ||
                   objects[k].y() + reach < band_min_.y() || objects[k].y() - reach > band_max_.y()))
      continue;
    for (const Shape& r : robot_shapes_)
      if (touchesCylinderAt(r, objects[k], margin)) return false;
    if (has_held_ && touchesCylinderAt(held_, objects[k], margin)) return false;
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
      if (touchesCylinderAt(s, g.center(cell), margin)) mask.set(cell);
    }
  return mask;
}

void CollisionWorld::boxCorners(std::vector<BoxCorners>& robot, BoxCorners& held) const {
  robot.resize(robot_shapes_.size());
  for (std::size_t i = 0; i < robot_shapes_.size(); ++i) cornersOf(robot_shapes_[i], robot[i]);
  if (has_held_) cornersOf(held_, held);
}

CellMask CollisionWorld::armCells(double margin) const {
  CellMask mask;
  for (const Shape& r : robot_shapes_) mask |= cellsTouchedBy(r, margin);
  return mask;
}

CellMask CollisionWorld::heldCells(double margin) const {
  return has_held_ ? cellsTouchedBy(held_, margin) : CellMask();
}

}  // namespace shelf
