#include <gtest/gtest.h>

#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/scene/instance.h"
#include "test_support.h"

using namespace shelf;

TEST(Scene, DefaultSceneHasThePapersGrid) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  EXPECT_EQ(s.grid.size(), 147);
  EXPECT_EQ(s.goal_cells.size(), 12u);
  EXPECT_NEAR(s.grid.center(0).x(), 0.89, 1e-12);
  EXPECT_NEAR(s.grid.center(146).x(), 1.25, 1e-12);
  EXPECT_NEAR(s.grid.center(146).y(), 0.595, 1e-12);
  // Object 6 goes to row 3, column 0.
  EXPECT_NEAR(s.grid.center(s.goal_cells[6]).x(), 1.07, 1e-12);
  EXPECT_NEAR(s.objectCenterZ(), 1.16, 1e-12);
  EXPECT_NEAR(graspZ(s, c.grasp), 1.255, 1e-12);
}

// A measured shelf pose: every position moves with it, the instance drawn from the same seed
// moves with it, nothing else changes.
TEST(Scene, MovedSceneCarriesItsPositionsAndDrawsTheSameInstanceMoved) {
  const Scene& s = test::scene();
  const Eigen::Vector3d offset(0.05, -0.02, 0.01);
  const Scene m = s.movedBy(offset);
  ASSERT_EQ(m.obstacles.size(), s.obstacles.size());
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    EXPECT_TRUE(m.obstacles[i].center.isApprox(s.obstacles[i].center + offset));
    EXPECT_EQ(m.obstacles[i].size, s.obstacles[i].size);
  }
  EXPECT_NEAR(m.objectCenterZ(), s.objectCenterZ() + 0.01, 1e-12);
  EXPECT_TRUE(m.grid.center(146).isApprox(s.grid.center(146) + offset.head<2>()));
  EXPECT_EQ(m.goal_cells, s.goal_cells);
  EXPECT_TRUE(m.insideShelf(s.grid.center(70) + offset.head<2>()));
  EXPECT_FALSE(m.insideShelf(Eigen::Vector2d(s.interior_min.x() - 0.001 + offset.x(), 0.0)));
  const Instance a = generateInstance(s, 8, 3), b = generateInstance(m, 8, 3);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t k = 0; k < a.objects.size(); ++k) {
    EXPECT_TRUE(b.objects[k].start.isApprox(a.objects[k].start + offset.head<2>(), 1e-9)) << k;
    EXPECT_EQ(b.objects[k].goal_cell, a.objects[k].goal_cell);
  }
}

// The support is the box the objects stand on, found by its top; the walls and the pedestal
// are not; a point just inside the open face is over it, one just in front of the shelf is not.
TEST(Scene, TheSupportIsTheBoxWhoseTopIsTheSurface) {
  const Scene& s = test::scene();
  int supports = 0;
  for (const Box& b : s.obstacles) {
    EXPECT_EQ(s.isSupport(b), b.name == "support") << b.name;
    supports += s.isSupport(b);
  }
  EXPECT_EQ(supports, 1);
  EXPECT_TRUE(s.overSupport(s.grid.center(70)));
  EXPECT_TRUE(s.overSupport(Eigen::Vector2d(s.interior_min.x() + 0.005, 0.0)));
  EXPECT_FALSE(s.overSupport(Eigen::Vector2d(s.interior_min.x() - 0.005, 0.0)));
  const Scene raised = s.movedBy(Eigen::Vector3d(0.0, 0.0, 0.02));
  EXPECT_TRUE(raised.isSupport(raised.obstacles[0]));
}

TEST(Scene, OffGridObjectOccupiesEveryOverlappingCell) {
  const Scene& s = test::scene();
  const Eigen::Vector2d between = 0.5 * (s.grid.center(0) + s.grid.center(22));  // diagonal gap
  const CellMask m = s.grid.overlapping(between, s.object_radius);
  EXPECT_TRUE(m.test(0));
  EXPECT_TRUE(m.test(1));
  EXPECT_TRUE(m.test(21));
  EXPECT_TRUE(m.test(22));
  EXPECT_EQ(m.count(), 4u);
  EXPECT_EQ(s.grid.overlapping(s.grid.center(30), s.object_radius).count(), 1u);
}

TEST(Scene, AbsentObjectsOccupyNothing) {
  const Scene& s = test::scene();
  const Instance inst = generateInstance(s, 4, 1);
  Arrangement a = Arrangement::start(inst);
  a.where[1] = 30;
  std::array<Eigen::Vector2d, kMaxObjects> xy;
  EXPECT_EQ(positionsExcept(s, inst, a, -1, xy), 4);
  EXPECT_TRUE(occupiedCells(s, inst, a).test(30));
  a.where[1] = Arrangement::kAbsent;
  a.where[2] = Arrangement::kAbsent;
  EXPECT_EQ(positionsExcept(s, inst, a, -1, xy), 2);
  EXPECT_EQ(positionsExcept(s, inst, a, 0, xy), 1);
  EXPECT_EQ(xy[0], inst.objects[3].start);
  EXPECT_EQ(occupiedCells(s, inst, a), s.grid.overlapping(inst.objects[0].start, s.object_radius) |
                                           s.grid.overlapping(inst.objects[3].start, s.object_radius));
}

TEST(Instance, GeneratedInstancesAreValidAndReproducible) {
  const Scene& s = test::scene();
  for (int n = 1; n <= 12; ++n) {
    const Instance a = generateInstance(s, n, 7), b = generateInstance(s, n, 7);
    ASSERT_EQ(a.size(), n);
    EXPECT_NO_THROW(validateInstance(a, s));
    for (int k = 0; k < n; ++k) {
      EXPECT_EQ(a.objects[k].start, b.objects[k].start);
      EXPECT_EQ(a.objects[k].goal_cell, s.goal_cells[k]);
      EXPECT_GE(a.objects[k].start.x(), s.sampling.x_min - 1e-9);
      EXPECT_LE(a.objects[k].start.x(), s.sampling.x_max + 1e-9);
      for (int j = 0; j < k; ++j)
        EXPECT_GE((a.objects[k].start - a.objects[j].start).norm(), s.sampling.min_separation - 1e-9);
    }
  }
  EXPECT_NE(generateInstance(s, 8, 1).objects[0].start, generateInstance(s, 8, 2).objects[0].start);
}

TEST(Instance, SaveLoadRoundTrip) {
  const Scene& s = test::scene();
  const Instance a = generateInstance(s, 10, 3);
  const std::string path = test::tempPath("round_trip.yaml");
  saveInstance(a, path);
  const Instance b = loadInstance(path, s);
  ASSERT_EQ(b.size(), a.size());
  for (int k = 0; k < a.size(); ++k) {
    EXPECT_EQ(b.objects[k].id, a.objects[k].id);
    EXPECT_NEAR((b.objects[k].start - a.objects[k].start).norm(), 0.0, 1e-4);
    EXPECT_EQ(b.objects[k].goal_cell, a.objects[k].goal_cell);
  }
}
