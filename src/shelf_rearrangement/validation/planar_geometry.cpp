#include "shelf_rearrangement/validation/planar_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace shelf {
namespace {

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

}  // namespace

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

}  // namespace shelf
