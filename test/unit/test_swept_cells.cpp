// Tests of the swept-cell labels' geometry: the planar shadow of a body inside the objects' slab
// and the cells a swept box adds to an edge's label.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "shelf_rearrangement/collision/swept_cells.h"
#include "test_support.h"

using namespace shelf;

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The corners of a box of half extents `half` at `pose`.
BoxCorners cornersOf(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half) {
  BoxCorners c;
  for (int k = 0; k < 8; ++k)
    c[k] =
        pose * Eigen::Vector3d((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(), (k & 4 ? 1 : -1) * half.z());
  return c;
}

Eigen::Isometry3d randomPose(std::mt19937_64& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized().toRotationMatrix();
  t.translation() = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
  return t;
}

// A box in the shelf near the objects' slab, and the same box a little moved and turned.
std::pair<BoxCorners, BoxCorners> sweptBox(const Scene& scene, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const CellGrid& g = scene.grid;
  const Eigen::Vector3d lo(g.origin().x(), g.origin().y(), scene.surface_z - 0.05);
  const Eigen::Vector3d hi(g.origin().x() + g.step() * (g.rows() - 1), g.origin().y() + g.step() * (g.cols() - 1),
                           scene.surface_z + scene.object_height + 0.05);
  const Eigen::Vector3d half(0.01 + 0.05 * u(rng), 0.01 + 0.05 * u(rng), 0.01 + 0.05 * u(rng));
  const Eigen::Isometry3d a = randomPose(rng, lo, hi);
  Eigen::Isometry3d b = a;
  b.translation() += 0.03 * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  b.linear() = b.linear() * Eigen::AngleAxisd(0.2 * (u(rng) - 0.5), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return {cornersOf(a, half), cornersOf(b, half)};
}

}  // namespace

// The shadow is the convex hull of the points inside the slab and of every point-to-point
// segment's crossings of its planes: counter-clockwise and strictly convex, each vertex one of
// those points, each of them inside or on it. Clouds of 16 points across the slab give dozens of
// crossings, so the hull's filtering of interior points is at work.
TEST(SweptCells, SlabShadowIsTheHullOfTheSlabPointsAndTheCrossings) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double lo = -0.3, hi = 0.4;
  std::vector<Eigen::Vector2d> scratch, hull;
  int filtered = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<Eigen::Vector3d> pts(16);
    for (auto& p : pts) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
    std::vector<Eigen::Vector2d> candidates;
    for (const auto& p : pts)
      if (p.z() >= lo && p.z() <= hi) candidates.emplace_back(p.x(), p.y());
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (std::size_t j = i + 1; j < pts.size(); ++j)
        for (double plane : {lo, hi})
          if ((pts[i].z() - plane) * (pts[j].z() - plane) < 0) {
            const double t = (plane - pts[i].z()) / (pts[j].z() - pts[i].z());
            candidates.emplace_back(pts[i].x() + t * (pts[j].x() - pts[i].x()),
                                    pts[i].y() + t * (pts[j].y() - pts[i].y()));
          }
    filtered += candidates.size() >= 16;
    slabShadow(pts.data(), static_cast<int>(pts.size()), lo, hi, scratch, hull);
    ASSERT_GE(hull.size(), 3u) << "trial " << trial;
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const Eigen::Vector2d &a = hull[k], &b = hull[(k + 1) % hull.size()], &c = hull[(k + 2) % hull.size()];
      EXPECT_GT(cross(a, b, c), 0.0) << "trial " << trial << ": not strictly convex at vertex " << k;
      bool listed = false;
      for (const auto& q : candidates) listed = listed || q == a;
      EXPECT_TRUE(listed) << "trial " << trial << ": vertex " << k << " is none of the points";
      for (const auto& q : candidates) EXPECT_GE(cross(a, b, q), -1e-12) << "trial " << trial << ": a point outside";
    }
  }
  EXPECT_GT(filtered, 1000);
}

// A swept box adds the same cells to a label that already holds some as to an empty one: the
// sweeps whose cells are all in already are skipped, never one that would add a cell. Labels
// holding a random third of the grid, exactly the sweep's cells, every cell but one of the
// sweep's, and every cell.
TEST(SweptCells, ASweepAddsTheSameCellsWhateverTheLabelHoldsAlready) {
  const Scene& scene = test::scene();
  SweptCellLabeler labeler(scene);
  std::mt19937_64 rng(5);
  int adding = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const auto [a, b] = sweptBox(scene, rng);
    CellMask alone;
    labeler.add(a, b, 0.002, 0.001, alone);
    if (alone.none()) continue;
    ++adding;
    std::vector<int> cells;
    for (int c = 0; c < scene.grid.size(); ++c)
      if (alone.test(c)) cells.push_back(c);
    for (int variant = 0; variant < 4; ++variant) {
      CellMask held;
      for (int c = 0; c < scene.grid.size(); ++c)
        if (variant >= 2 || (variant == 0 && rng() % 3 == 0)) held.set(c);
      if (variant == 1) held = alone;
      if (variant == 2) held.reset(cells[rng() % cells.size()]);
      CellMask grown = held;
      labeler.add(a, b, 0.002, 0.001, grown);
      EXPECT_EQ(grown, held | alone) << "trial " << trial << " variant " << variant;
    }
  }
  EXPECT_GT(adding, 500);
}
