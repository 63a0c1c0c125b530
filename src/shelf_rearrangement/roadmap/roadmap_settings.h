#pragma once
#include <Eigen/Core>
#include <string>

#include "shelf_rearrangement/collision/collision_settings.h"
#include "shelf_rearrangement/grasps/grasp_settings.h"
#include "shelf_rearrangement/robot/robot_settings.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/util/units.h"

namespace shelf {

class YamlReader;

// How the labeled roadmap is built (section roadmap:). Everything but the cache folder is part of
// the roadmap's fingerprint (roadmapFingerprint).
struct RoadmapSettings {
  int nodes = 16000;             // sampled nodes (pre-grasps and home come on top)
  double biased_fraction = 0.5;  // share of samples with the tool in the biased region
  Eigen::Vector3d biased_region_min{0.84, -0.605, 1.285};
  Eigen::Vector3d biased_region_max{1.255, 0.605, 1.525};
  bool include_pregrasps = true;
  double k_scale = 3.5;                // k = floor(k_scale * e * (1 + 1/dof) * ln n)
  double edge_step = 2.0 * kDegToRad;  // rad, max-norm: edges are checked and labelled at this step
  unsigned seed = 1;
  std::string cache_dir = "~/.ros/shelf_rearrangement";  // a leading ~ stands for $HOME
};

// How a motion query joins the roadmap and repairs its path (RoadmapPlanner; section motion:).
struct RoadmapQuerySettings {
  int connect_neighbours = 20;  // nearest nodes tried when joining a configuration to the roadmap
  int max_lazy_repairs = 30;    // A* reruns after an edge of its path fails the exact check
};

// Everything a roadmap is built from beside the robot model, as the loaded config holds it.
struct RoadmapInputs {
  const Scene& scene;
  const IkSettings& ik;
  const CollisionSettings& collision;
  const GraspSettings& grasp;
  const RoadmapSettings& roadmap;
};

// Throw InputError naming the file and key.
RoadmapSettings readRoadmapSettings(const YamlReader& root);
RoadmapQuerySettings readRoadmapQuerySettings(const YamlReader& root);

}  // namespace shelf
