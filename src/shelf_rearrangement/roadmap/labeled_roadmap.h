#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "shelf_rearrangement/grasps/grasp_set.h"
#include "shelf_rearrangement/roadmap/roadmap_settings.h"
#include "shelf_rearrangement/util/progress.h"

namespace shelf {

// The paper's labeled roadmap (section IV-C), built once offline. Nodes are configurations
// valid against robot and shelf: the home configuration, the pre-grasps of every cell's grasps,
// samples with the tool in the shelf above the objects, and uniform samples. Edges join k
// nearest neighbours and are valid against robot and shelf at the label step. Each edge carries
// as bitsets over the grid cells:
//   transit  - cells whose standing object the arm's sweep touches,
//   transfer - the same plus the cells the held object touches,
// and whether the held object can pass at all. Adjacency is CSR: the neighbours of node v are
// targets[offsets[v] .. offsets[v+1]), with the undirected edge index in edge_of.
struct LabeledRoadmap {
  int dof = 0;
  std::vector<double> configs;  // node-major, dof values per node
  std::vector<int> offsets, targets, edge_of;
  std::vector<float> edge_length;  // joint-space Euclidean, per undirected edge
  std::vector<CellMask> transit, transfer;
  // The same labels per half-edge h, in CSR order (half_transit[h] = transit[edge_of[h]]): A*
  // reads a node's edges -- 81 on average -- from contiguous memory instead of scattered places.
  // Derived, not cached: indexHalfEdges() sets them (buildRoadmap and loadRoadmap call it).
  std::vector<CellMask> half_transit, half_transfer;
  std::vector<uint8_t> holdable;                // per edge: the held object touches neither shelf nor arm
  std::vector<std::pair<int, int>> edges;       // endpoints per undirected edge
  std::vector<PositionGrasps> cell_grasps;      // per grid cell (its pre-grasps are nodes)
  std::vector<std::vector<int>> pregrasp_node;  // [cell][grasp] -> node
  int home_node = 0;

  int nodeCount() const { return static_cast<int>(offsets.size()) - 1; }
  int edgeCount() const { return static_cast<int>(edges.size()); }
  Eigen::Map<const Eigen::VectorXd> node(int v) const {
    return Eigen::Map<const Eigen::VectorXd>(configs.data() + static_cast<std::size_t>(v) * dof, dof);
  }
  JointVector nodeConfig(int v) const { return JointVector(node(v)); }
  void indexHalfEdges();
};

struct RoadmapBuildInfo {
  double seconds = 0.0;
  bool loaded_from_cache = false;
  std::string cache_path;
  std::string cache_note;  // why the cache was not used, if it was not
};

// Builds the roadmap on `threads` threads (0: all cores), one CollisionWorld per thread.
// Deterministic for given inputs (roadmap.seed), whatever the thread count.
LabeledRoadmap buildRoadmap(const RoadmapInputs& inputs, std::shared_ptr<const RobotModel> robot, int threads,
                            const Progress::Sink& progress);

// Text that changes whenever anything a roadmap depends on changes: the inputs (but the cache
// folder), the robot's chain and the URDF's text.
std::string roadmapFingerprint(const RoadmapInputs& inputs, const RobotModel& robot);

// The cache file: a format version, a hash of everything the roadmap was built from
// (roadmapFingerprint) and a checksum of the payload.
// roadmap_<hash>.bin in cache_dir, the hash of the fingerprint: scenes that need different
// roadmaps keep a file each, and scenes that differ only in what the roadmap does not depend on
// (their goals, say) share one.
std::string defaultCachePath(const RoadmapInputs& inputs, const RobotModel& robot);
void saveRoadmap(const LabeledRoadmap& roadmap, uint64_t source_hash, const std::string& path);
// Returns false (with the reason) when the file is missing, truncated, damaged or stale.
bool loadRoadmap(const std::string& path, uint64_t source_hash, int dof, LabeledRoadmap& out, std::string& why);
// The same from the file's bytes; `path` names them in the reason.
bool loadRoadmap(const char* data, std::size_t size, const std::string& path, uint64_t source_hash, int dof,
                 LabeledRoadmap& out, std::string& why);
uint64_t sourceHash(const RoadmapInputs& inputs, const RobotModel& robot);

// Load when the cache matches, otherwise build (warning through `progress` why) and save.
LabeledRoadmap loadOrBuildRoadmap(const RoadmapInputs& inputs, std::shared_ptr<const RobotModel> robot,
                                  const std::string& cache_path, bool force_rebuild, int threads,
                                  const Progress::Sink& progress, RoadmapBuildInfo& info);

}  // namespace shelf
