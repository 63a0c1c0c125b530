// The shipped configuration (config/shelf_scene.yaml): the text the roadmap cache is keyed on is
// pinned, so that moving settings between structs never invalidates the roadmaps users have
// cached.
#include <gtest/gtest.h>

#include <string>

#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

// Everything of the fingerprint before the URDF's text, as the shipped config gives it
// (precision 17, Eigen's padded columns). A change here invalidates every cached roadmap: make
// it on purpose, together with the roadmap it belongs to, never as a side effect.
const char* const kShippedFingerprintHead =
    "support 0.5  1.5 1.23 1.0900000000000001                   0 0.41999999999999998;"
    "wall_right                  0.5 0.0050000000000000001                   0.5  1.0900000000000001 "
    "-0.74750000000000005   1.2849999999999999;"
    "wall_left                  0.5 0.0050000000000000001                   0.5 1.0900000000000001 "
    "0.74750000000000005  1.2849999999999999;"
    "wall_back0.0050000000000000001                  1.49                   0.51.3374999999999999"
    "                  0 1.2849999999999999;"
    "ceiling                  0.5                   1.5 0.00500000000000000011.0900000000000001"
    "                  0 1.5375000000000001;"
    "pedestal0.91500000000000004                0.62                0.19                   0"
    "                    0 -0.10000000000000001;"
    "1.03499999999999990.0299999999999999990.257210.059999999999999998 0.89000000000000001 "
    "-0.60499999999999998;"
    "torso_joint_b1,arm_right_joint_1_s,arm_right_joint_2_l,arm_right_joint_3_e,arm_right_joint_4_u,"
    "arm_right_joint_5_r,arm_right_joint_6_b,arm_right_joint_7_t,base_linkee;"
    "0,0.26179938779914941,-0.26179938779914941,0.52359877559829882,-0.52359877559829882,"
    "0.78539816339744828,-0.78539816339744828,0.0299999999999999990.0500000000000000031 0 0;"
    "302000.000500000000000000010.0050000000000000001160000.5 0.83999999999999997 -0.60499999999999998"
    "   1.2849999999999999 1.2549999999999999 0.60499999999999998  1.524999999999999913.5"
    "0.0349065850398865910.008726646259971647710.002;";
// The hash of the whole text, URDF included, as the shipped config and URDF give it.
constexpr uint64_t kShippedSourceHash = 0x56a10699e1d32c8eull;
constexpr std::size_t kShippedFingerprintSize = 12913;

}  // namespace

TEST(Config, RoadmapFingerprintOfTheShippedConfigIsPinned) {
  const std::string f = test::scene().fingerprint();
  const std::string head = kShippedFingerprintHead;
  EXPECT_EQ(f.substr(0, head.size()), head);
  EXPECT_EQ(f.compare(head.size(), 5, "<?xml"), 0) << "the URDF's text follows the settings";
  EXPECT_EQ(f.size(), kShippedFingerprintSize);
  EXPECT_EQ(sourceHash(test::scene()), kShippedSourceHash);
}
