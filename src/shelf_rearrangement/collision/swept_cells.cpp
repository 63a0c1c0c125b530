#include "shelf_rearrangement/collision/swept_cells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace shelf {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Drops the points strictly inside the polygon of the extreme points in x, y, x + y and x - y
// (Akl-Toussaint): none of them is a vertex of the hull, so the hull is the same, from fewer
// points to sort.
void dropInteriorPoints(std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() < 16) return;
  const auto keyed = [&pts](auto key) {
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      if (key(pts[i]) < key(pts[lo])) lo = i;
      if (key(pts[i]) > key(pts[hi])) hi = i;
    }
    return std::pair<Eigen::Vector2d, Eigen::Vector2d>{pts[lo], pts[hi]};
  };
  const auto [min_x, max_x] = keyed([](const Eigen::Vector2d& p) { return p.x(); });
  const auto [min_y, max_y] = keyed([](const Eigen::Vector2d& p) { return p.y(); });
  const auto [min_s, max_s] = keyed([](const Eigen::Vector2d& p) { return p.x() + p.y(); });
  const auto [min_d, max_d] = keyed([](const Eigen::Vector2d& p) { return p.x() - p.y(); });
  // Counter-clockwise: the lowest, the lowest-right, the rightmost, ... around.
  const std::array<Eigen::Vector2d, 8> ring{min_y, max_d, max_x, max_s, max_y, min_d, min_x, min_s};
  const auto strictlyInside = [&ring](const Eigen::Vector2d& p) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      if (cross(ring[i], ring[(i + 1) % ring.size()], p) <= 0) return false;
    return true;
  };
  pts.erase(std::remove_if(pts.begin(), pts.end(), strictlyInside), pts.end());
}

// Andrew's monotone chain; `pts` is reordered. Hull counter-clockwise, no repeated first point.
void convexHull(std::vector<Eigen::Vector2d>& pts, std::vector<Eigen::Vector2d>& hull) {
  dropInteriorPoints(pts);
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  hull.assign(2 * pts.size(), Eigen::Vector2d::Zero());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(pts.size() > 1 ? k - 1 : pts.size());
}

}  // namespace

double distanceToPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  if (poly.size() == 1) return (p - poly[0]).norm();
  bool inside = poly.size() >= 3;
  double best = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    if (cross(a, b, p) < 0) inside = false;
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return inside ? 0.0 : best;
}

void slabShadow(const Eigen::Vector3d* v, int count, double lo, double hi, std::vector<Eigen::Vector2d>& scratch,
                std::vector<Eigen::Vector2d>& hull) {
  scratch.clear();
  for (int i = 0; i < count; ++i)
    if (v[i].z() >= lo && v[i].z() <= hi) scratch.emplace_back(v[i].x(), v[i].y());
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j) {
      const double zi = v[i].z(), zj = v[j].z();
      for (double plane : {lo, hi})
        if ((zi - plane) * (zj - plane) < 0) {
          const double t = (plane - zi) / (zj - zi);
          scratch.emplace_back(v[i].x() + t * (v[j].x() - v[i].x()), v[i].y() + t * (v[j].y() - v[i].y()));
        }
    }
  hull.clear();
  if (!scratch.empty()) convexHull(scratch, hull);
}

SweptCellLabeler::SweptCellLabeler(const Scene& scene) : scene_(scene) {
  points_.reserve(16 + 120 * 2);
  hull_.reserve(2 * (16 + 120 * 2));
}

void SweptCellLabeler::add(const BoxCorners& a, const BoxCorners& b, double clearance, double deviation,
                           CellMask& cells) {
  const double c = clearance + deviation;
  const double lo = scene_.surface_z - c, hi = scene_.surface_z + scene_.object_height + c;
  const double reach = scene_.object_radius + c;
  std::array<Eigen::Vector3d, 16> v;
  for (int i = 0; i < 8; ++i) {
    v[i] = a[i];
    v[8 + i] = b[i];
  }
  // Quick rejection: the corners' box against the slab and the grid's extent.
  Eigen::Vector3d mn = v[0], mx = v[0];
  for (const auto& p : v) {
    mn = mn.cwiseMin(p);
    mx = mx.cwiseMax(p);
  }
  const CellGrid& g = scene_.grid;
  if (mx.z() < lo || mn.z() > hi) return;
  const int row_lo = std::max(0, static_cast<int>(std::ceil((mn.x() - reach - g.origin().x()) / g.step())));
  const int row_hi = std::min(g.rows() - 1, static_cast<int>(std::floor((mx.x() + reach - g.origin().x()) / g.step())));
  const int col_lo = std::max(0, static_cast<int>(std::ceil((mn.y() - reach - g.origin().y()) / g.step())));
  const int col_hi = std::min(g.cols() - 1, static_cast<int>(std::floor((mx.y() + reach - g.origin().y()) / g.step())));
  if (row_lo > row_hi || col_lo > col_hi) return;
  // Nothing to add when every cell within reach is in already (the sweeps of an edge's
  // consecutive pieces overlap).
  bool all_in = true;
  for (int row = row_lo; row <= row_hi && all_in; ++row)
    for (int col = col_lo; col <= col_hi && all_in; ++col) all_in = cells.test(g.index(row, col));
  if (all_in) return;

  slabShadow(v.data(), 16, lo, hi, points_, hull_);
  if (hull_.empty()) return;
  for (int row = row_lo; row <= row_hi; ++row)
    for (int col = col_lo; col <= col_hi; ++col) {
      const int cell = g.index(row, col);
      if (!cells.test(cell) && distanceToPolygon(g.center(cell), hull_) < reach) cells.set(cell);
    }
}

}  // namespace shelf
