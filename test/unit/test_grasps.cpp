// Grasps of every grid cell: coverage, poses, pre-grasps, footprints and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>

#include "shelf_rearrangement/grasps/grasp_set.h"
#include "shelf_rearrangement/util/interpolation.h"
#include "test_support.h"

using namespace shelf;

namespace {

class GraspsOfAllCells : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Config& c = test::config();
    world_ = std::make_unique<CollisionWorld>(c.scene, test::robot(), c.ik);
    gen_ = std::make_unique<GraspGenerator>(*world_, c.grasp, c.collision);
    all_ = std::make_unique<std::vector<PositionGrasps>>(gen_->forAllCells(1));
  }
  static void TearDownTestSuite() {
    all_.reset();
    gen_.reset();
    world_.reset();
  }
  static std::unique_ptr<CollisionWorld> world_;
  static std::unique_ptr<GraspGenerator> gen_;
  static std::unique_ptr<std::vector<PositionGrasps>> all_;
};
std::unique_ptr<CollisionWorld> GraspsOfAllCells::world_;
std::unique_ptr<GraspGenerator> GraspsOfAllCells::gen_;
std::unique_ptr<std::vector<PositionGrasps>> GraspsOfAllCells::all_;

}  // namespace

TEST_F(GraspsOfAllCells, CoverageReachesTheFigures) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  ASSERT_EQ(static_cast<int>(all_->size()), s.grid.size());
  int with = 0, total = 0;
  std::string missing;
  for (const PositionGrasps& pg : *all_) {
    EXPECT_LE(pg.grasps.size(), c.grasp.approach_yaws.size());
    if (!pg.grasps.empty())
      ++with;
    else {
      missing += " cell " + std::to_string(pg.cell) + " (" + pg.failure + ")";
      EXPECT_FALSE(pg.failure.empty());
    }
    total += static_cast<int>(pg.grasps.size());
  }
  EXPECT_GE(with, 145) << "cells without a grasp:" << missing;
  EXPECT_GE(total, 850);
  RecordProperty("cells_with_grasp", with);
  RecordProperty("grasps_total", total);
  RecordProperty("cells_without_grasp", missing);
}

TEST_F(GraspsOfAllCells, GraspAndPregraspPosesMatchTheirTargets) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  Kinematics& kin = world_->kinematics();
  for (const PositionGrasps& pg : *all_) {
    EXPECT_EQ(pg.cell, &pg - all_->data());
    for (const Grasp& g : pg.grasps) {
      const auto [dp, dr] = Kinematics::poseError(kin.toolPose(g.q_grasp), gen_->toolTarget(pg.xy, g.yaw, 0.0));
      EXPECT_LE(dp, c.ik.position_tolerance + 1e-9);
      EXPECT_LE(dr, c.ik.orientation_tolerance + 1e-9);
      const double lift = c.grasp.lift_height;
      ASSERT_NEAR(lift, 0.01, 1e-12);
      const Eigen::Isometry3d lifted_target = gen_->toolTarget(pg.xy, g.yaw, 0.0, lift);
      const auto [lp, lr] = Kinematics::poseError(kin.toolPose(g.q_lifted), lifted_target);
      EXPECT_LE(lp, c.ik.position_tolerance + 1e-9);
      EXPECT_LE(lr, c.ik.orientation_tolerance + 1e-9);
      const Eigen::Isometry3d pre_target = gen_->toolTarget(pg.xy, g.yaw, 0.05, lift);
      const auto [pp, pr] = Kinematics::poseError(kin.toolPose(g.q_pregrasp), pre_target);
      EXPECT_LE(pp, c.ik.position_tolerance + 1e-9);
      EXPECT_LE(pr, c.ik.orientation_tolerance + 1e-9);
      // The lifted pose is straight above the grasp; the pre-grasp 0.05 back from it along the
      // horizontal approach.
      const Eigen::Vector3d up = lifted_target.translation() - gen_->toolTarget(pg.xy, g.yaw, 0.0).translation();
      EXPECT_NEAR((up - Eigen::Vector3d(0, 0, lift)).norm(), 0.0, 1e-12);
      const Eigen::Vector3d back = lifted_target.translation() - pre_target.translation();
      EXPECT_NEAR(back.norm(), 0.05, 1e-12);
      EXPECT_NEAR(back.z(), 0.0, 1e-12);
      EXPECT_NEAR(std::atan2(back.y(), back.x()), g.yaw, 1e-9);
      EXPECT_NEAR((kin.toolPose(g.q_lifted).translation() - kin.toolPose(g.q_pregrasp).translation()).norm(), 0.05,
                  2 * c.ik.position_tolerance);
      // Grasp point: on the axis, below_top under the top.
      EXPECT_NEAR(kin.toolPose(g.q_grasp).translation().z(), graspZ(s, c.grasp), c.ik.position_tolerance);
      EXPECT_TRUE(kin.robot().withinLimits(g.q_grasp));
      EXPECT_TRUE(kin.robot().withinLimits(g.q_lifted));
      EXPECT_TRUE(kin.robot().withinLimits(g.q_pregrasp));
    }
  }
}

TEST_F(GraspsOfAllCells, OwnFootprintIsNeverAColliderAndGraspsAreValid) {
  const Config& c = test::config();
  for (const PositionGrasps& pg : *all_) {
    ASSERT_GE(pg.cell, 0);
    EXPECT_TRUE(pg.footprint.test(pg.cell));
    EXPECT_EQ(pg.footprint.count(), 1u);
    for (const Grasp& g : pg.grasps) {
      EXPECT_FALSE(g.grasp_cells.test(pg.cell));
      EXPECT_FALSE(g.pregrasp_cells.test(pg.cell));
      EXPECT_FALSE(g.approach_cells.test(pg.cell));
      EXPECT_FALSE(g.holding_cells.test(pg.cell));
      EXPECT_FALSE(g.allCells().test(pg.cell));
      // Both configurations are valid against the shelf with the planner's margin.
      world_->setConfiguration(g.q_grasp);
      EXPECT_TRUE(world_->robotValid(c.collision.safety_margin));
      world_->setConfiguration(g.q_pregrasp);
      EXPECT_TRUE(world_->robotValid(c.collision.safety_margin));
    }
  }
}

TEST_F(GraspsOfAllCells, SameSeedGivesIdenticalGrasps) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  // A second, independent world and generator, on a sample of cells.
  CollisionWorld other(s, test::robot(), c.ik);
  GraspGenerator gen(other, c.grasp, c.collision);
  for (int c : {0, 10, 20, 31, 52, 73, 94, 115, 136, 146}) {
    const PositionGrasps again = gen.generate(s.grid.center(c), 1u * 7919u + c);
    const PositionGrasps& first = (*all_)[c];
    ASSERT_EQ(again.grasps.size(), first.grasps.size()) << "cell " << c;
    for (std::size_t k = 0; k < again.grasps.size(); ++k) {
      EXPECT_EQ(again.grasps[k].yaw, first.grasps[k].yaw);
      EXPECT_EQ(again.grasps[k].q_grasp, first.grasps[k].q_grasp);
      EXPECT_EQ(again.grasps[k].q_pregrasp, first.grasps[k].q_pregrasp);
      EXPECT_EQ(again.grasps[k].allCells(), first.grasps[k].allCells());
      EXPECT_EQ(again.grasps[k].holding_cells, first.grasps[k].holding_cells);
    }
  }
}

// With several postures compared, the grasp of a cell's first yaw (whose search starts where the
// single-posture one does) touches no more cells than the first valid posture, and fewer at some
// cells; no yaw is lost.
TEST_F(GraspsOfAllCells, ComparingPosturesKeepsTheOneTouchingFewestCells) {
  const Config& c = test::config();
  const Scene& s = c.scene;
  GraspSettings compared = c.grasp;
  compared.postures = 3;
  CollisionWorld other(s, test::robot(), c.ik);
  GraspGenerator gen(other, compared, c.collision);
  const auto touched = [](const Grasp& g) { return (g.allCells() | g.holding_cells).count(); };
  int fewer = 0;
  for (int c : {22, 24, 27, 30, 45, 49, 52, 56, 66, 70, 73, 77, 88, 94, 98}) {
    const PositionGrasps best = gen.generate(s.grid.center(c), 1u * 7919u + c);
    const PositionGrasps& first = (*all_)[c];
    ASSERT_EQ(best.grasps.size(), first.grasps.size()) << "cell " << c;
    ASSERT_FALSE(first.grasps.empty()) << "cell " << c;
    EXPECT_EQ(best.grasps[0].yaw, first.grasps[0].yaw);
    EXPECT_LE(touched(best.grasps[0]), touched(first.grasps[0])) << "cell " << c;
    fewer += touched(best.grasps[0]) < touched(first.grasps[0]);
  }
  EXPECT_GT(fewer, 0);
}

TEST(Grasps, InterpolationSegmentsRespectTheStep) {
  JointVector a = JointVector::Zero(8), b = JointVector::Zero(8);
  b[3] = 0.1;
  b[5] = -0.05;
  const int n = interpolationSegments(a, b, 0.0087);
  EXPECT_EQ(n, static_cast<int>(std::ceil(0.1 / 0.0087)));
  EXPECT_LE(0.1 / n, 0.0087 + 1e-12);
  EXPECT_EQ(interpolationSegments(a, a, 0.0087), 1);
}

TEST_F(GraspsOfAllCells, SeedingFromTheCellsAroundKeepsTheGraspsOfOffGridPositions) {
  // Off-grid starts get their grasps from generateAmong: IK from the postures of the cells
  // around, no random restarts, the full search where that finds none. Against the full search
  // at random start positions: the yaws it finds, and the validity of what it returns.
  const Config& c = test::config();
  const Scene& s = c.scene;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> x(s.sampling.x_min, s.sampling.x_max), y(s.sampling.y_min, s.sampling.y_max);
  int full_yaws = 0, lost = 0, gained = 0;
  for (int i = 0; i < 61; ++i) {
    // The last: a start by the unreachable back corner where seeds from the cells around alone
    // found no grasp (9 objects, seed 16).
    const Eigen::Vector2d p = i < 60 ? Eigen::Vector2d(x(rng), y(rng)) : Eigen::Vector2d(1.254, -0.570);
    const unsigned seed = 500u + static_cast<unsigned>(i);
    const PositionGrasps full = gen_->generate(p, seed), among = gen_->generateAmong(p, seed, *all_);
    auto has = [](const PositionGrasps& pg, double yaw) {
      for (const Grasp& g : pg.grasps)
        if (g.yaw == yaw) return true;
      return false;
    };
    for (double yaw : c.grasp.approach_yaws) {
      full_yaws += has(full, yaw);
      lost += has(full, yaw) && !has(among, yaw);
      gained += !has(full, yaw) && has(among, yaw);
    }
    EXPECT_EQ(among.footprint, full.footprint);
    for (const Grasp& g : among.grasps) {
      const auto [dp, dr] =
          Kinematics::poseError(world_->kinematics().toolPose(g.q_grasp), gen_->toolTarget(p, g.yaw, 0.0));
      EXPECT_LT(dp, c.ik.position_tolerance);
      EXPECT_LT(dr, c.ik.orientation_tolerance);
      EXPECT_FALSE(intersects(g.allCells() | g.holding_cells, among.footprint));
      world_->setConfiguration(g.q_grasp);
      EXPECT_TRUE(world_->robotValid(c.collision.safety_margin));
    }
  }
  RecordProperty("yaws_full_search", full_yaws);
  RecordProperty("yaws_lost", lost);
  RecordProperty("yaws_gained", gained);
  std::cout << "full search " << full_yaws << " yaws, seeded " << lost << " lost, " << gained << " gained\n";
  EXPECT_EQ(lost, 0);
}
