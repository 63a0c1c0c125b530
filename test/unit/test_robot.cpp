// Kinematics of the 8-DOF robot: FK against a chain product computed here independently of KDL
// (from FACTS.md's joint table, hard-coded), the Jacobian against finite differences of FK, and
// the IK round trip.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "shelf_rearrangement/robot/kinematics.h"
#include "test_support.h"

using namespace shelf;

namespace {

// FACTS.md "Robot": origin xyz, origin rpy, axis (zero axis: fixed joint).
struct JointRow {
  double xyz[3];
  double rpy[3];
  double axis[3];
};
const JointRow kChain[] = {
    {{0.09257, 0, 0.877}, {0, 0, 0}, {0, 0, 1}},                 // torso_joint_b1
    {{0.09996, -0.0375, 0.32214}, {1.57, 0, -3.14}, {0, 0, 1}},  // arm_right_joint_1_s
    {{0, 0.0427, -0.2255}, {-1.57, 0, 0}, {0, 0, 1}},            // arm_right_joint_2_l
    {{0, 0.1790, -0.0454}, {1.57, 0, 0}, {0, 0, 1}},             // arm_right_joint_3_e
    {{0, -0.0175, -0.181}, {-1.57, 0, 0}, {0, 0, -1}},           // arm_right_joint_4_u
    {{0, 0.2036, 0.0155}, {1.57, 0, 0}, {0, 0, -1}},             // arm_right_joint_5_r
    {{0, 0.0130, -0.155}, {-1.57, 0, 0}, {0, 0, -1}},            // arm_right_joint_6_b
    {{0, 0.144, -0.015}, {1.57, 0, 0}, {0, 0, -1}},              // arm_right_joint_7_t
    {{0, 0, -0.025}, {0, 0, -3.13}, {0, 0, 0}},                  // tool0 (fixed)
    {{0, 0, 0}, {3.1416, 0, 1.57}, {0, 0, 0}},                   // gripper mount (fixed)
    {{0, 0, 0.135}, {0, 0, 0}, {0, 0, 0}},                       // tool point ee (fixed)
};

// URDF roll-pitch-yaw: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rpyToMatrix(const double rpy[3]) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d handFk(const JointVector& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  int j = 0;
  for (const JointRow& row : kChain) {
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    origin.linear() = rpyToMatrix(row.rpy);
    origin.translation() = Eigen::Vector3d(row.xyz[0], row.xyz[1], row.xyz[2]);
    t = t * origin;
    const Eigen::Vector3d axis(row.axis[0], row.axis[1], row.axis[2]);
    if (axis.norm() > 0) {
      Eigen::Isometry3d rot = Eigen::Isometry3d::Identity();
      rot.linear() = Eigen::AngleAxisd(q[j++], axis.normalized()).toRotationMatrix();
      t = t * rot;
    }
  }
  return t;
}

JointVector config(std::initializer_list<double> v) {
  JointVector q(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

std::vector<JointVector> fixedConfigurations() {
  return {test::robot()->home(),
          config({0.3, -0.5, 0.4, 1.0, -1.2, 0.7, -0.9, 2.0}),
          config({-1.2, 1.5, -1.1, -2.0, 0.5, -2.5, 1.3, -0.4}),
          config({1.5, 3.0, 1.8, 2.9, 2.3, 3.1, -1.8, 3.1}),
          config({0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}),
          config({-0.7, -2.2, 0.9, -0.3, -1.9, 1.1, 0.6, -2.7})};
}

}  // namespace

TEST(Kinematics, ChainMatchesTheJointTable) {
  const auto& r = *test::robot();
  ASSERT_EQ(r.dof(), 8);
  EXPECT_EQ(r.jointNames().front(), "torso_joint_b1");
  EXPECT_EQ(r.jointNames().back(), "arm_right_joint_7_t");
  EXPECT_NEAR(r.lower()[0], -1.58, 1e-12);
  EXPECT_NEAR(r.upper()[2], 1.90, 1e-12);
  EXPECT_NEAR(r.upper()[4], 2.36, 1e-12);
  EXPECT_NEAR(r.maxVelocity()[7], 6.97, 1e-12);
  EXPECT_NEAR(r.home()[4], -2.08, 1e-12);
  EXPECT_EQ(r.links().back().name, "ee");
}

TEST(Kinematics, ToolPoseMatchesHandComputedChain) {
  Kinematics kin(test::robot(), test::config().ik);
  for (const JointVector& q : fixedConfigurations()) {
    const Eigen::Isometry3d expected = handFk(q);
    const Eigen::Isometry3d got = kin.toolPose(q);
    const auto [dp, dr] = Kinematics::poseError(expected, got);
    EXPECT_LE(dp, 1e-6) << "q = " << q.transpose();
    EXPECT_LE(dr, 1e-6) << "q = " << q.transpose();
    // The last link pose of linkPoses is the tool too.
    std::vector<Eigen::Isometry3d> poses;
    kin.linkPoses(q, poses);
    ASSERT_EQ(poses.size(), test::robot()->links().size());
    EXPECT_LE(Kinematics::poseError(poses.back(), expected).first, 1e-6);
  }
}

TEST(Kinematics, ChainProductMatchesKdlForEveryLink) {
  // The collision checks' own chain product against KDL's recursive solver, which the
  // validator uses: every link, 1000 random configurations, also outside the joint limits.
  Kinematics kin(test::robot(), test::config().ik);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-2 * M_PI, 2 * M_PI);
  std::vector<Eigen::Isometry3d> fast, reference;
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    JointVector q(test::robot()->dof());
    for (int j = 0; j < q.size(); ++j) q[j] = angle(rng);
    kin.linkPoses(q, fast);
    kin.linkPosesReference(q, reference);
    ASSERT_EQ(fast.size(), reference.size());
    for (std::size_t k = 0; k < fast.size(); ++k)
      worst = std::max(worst, (fast[k].matrix() - reference[k].matrix()).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(Kinematics, HomeToolPointIsInFrontOfTheRobot) {
  // A sanity figure of the hand chain at home (no KDL involved): the tool point sits in front
  // of the torso, between the base top and the shelf.
  const Eigen::Vector3d p = handFk(test::robot()->home()).translation();
  EXPECT_GT(p.x(), 0.0);
  EXPECT_LT(p.x(), 0.84);
  EXPECT_GT(p.z(), 0.5);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  Kinematics kin(test::robot(), test::config().ik);
  const double h = 1e-6;
  for (const JointVector& q : fixedConfigurations()) {
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = kin.jacobian(q);
    ASSERT_EQ(J.cols(), q.size());
    for (int i = 0; i < q.size(); ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d tp = kin.toolPose(qp), tm = kin.toolPose(qm);
      const Eigen::Vector3d dv = (tp.translation() - tm.translation()) / (2 * h);
      // Angular velocity: the rotation from tm to tp, in the base frame, over 2h.
      const Eigen::AngleAxisd aa(tp.linear() * tm.linear().transpose());
      const Eigen::Vector3d dw = aa.axis() * aa.angle() / (2 * h);
      EXPECT_LE((J.block<3, 1>(0, i) - dv).norm(), 1e-6) << "joint " << i << " q = " << q.transpose();
      EXPECT_LE((J.block<3, 1>(3, i) - dw).norm(), 1e-6) << "joint " << i << " q = " << q.transpose();
    }
  }
}

TEST(Kinematics, IkRoundTripOnThousandRandomConfigurations) {
  const auto robot = test::robot();
  Kinematics kin(robot, test::config().ik);
  std::mt19937_64 rng(12345);
  int solved = 0;
  const int n = 1000;
  for (int t = 0; t < n; ++t) {
    const JointVector q = uniformConfiguration(*robot, rng);
    const Eigen::Isometry3d target = kin.toolPose(q);
    const JointVector seed = uniformConfiguration(*robot, rng);
    JointVector out;
    if (!kin.solve(target, seed, rng, out)) continue;
    ++solved;
    const auto [dp, dr] = Kinematics::poseError(kin.toolPose(out), target);
    EXPECT_LE(dp, 1e-3);
    EXPECT_LE(dr, 0.01);
    EXPECT_TRUE(robot->withinLimits(out)) << out.transpose();
  }
  EXPECT_GE(solved, 990) << solved << " of " << n << " solved";
  RecordProperty("ik_solved", solved);
}

// KDL's IK calls Eigen's JacobiSVD<MatrixXd>::allocate, which OMPL exports too, built from a
// different Eigen: the dynamic linker binds KDL's call to the library loaded first, and OMPL's
// corrupts KDL's solver. Every binary of the package names orocos-kdl first; this one is checked.
TEST(Kinematics, KdlsEigenInstantiationsAreKdlsOwn) {
  const char* allocate = "_ZN5Eigen9JacobiSVDINS_6MatrixIdLin1ELin1ELi0ELin1ELin1EEELi2EE8allocateEllj";
  void* bound = dlsym(RTLD_DEFAULT, allocate);
  ASSERT_NE(bound, nullptr) << "orocos-kdl no longer exports " << allocate;
  Dl_info info;
  ASSERT_NE(dladdr(bound, &info), 0);
  EXPECT_NE(std::string(info.dli_fname).find("orocos-kdl"), std::string::npos)
      << "KDL's IK would run OMPL's instantiation, from " << info.dli_fname;
}
