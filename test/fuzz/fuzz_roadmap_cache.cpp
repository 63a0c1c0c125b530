// The roadmap cache reader (loadRoadmap) on arbitrary bytes: a roadmap is accepted with every
// index its users follow in range, or refused with a reason. Never a crash or a huge allocation.
// In this build the reader skips the payload checksum (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION).
#include <cstdlib>
#include <cstring>
#include <vector>

#include "shelf_rearrangement/roadmap/labeled_roadmap.h"

using namespace shelf;

namespace {

constexpr int kDof = 8;
// The header: magic (8 bytes), version (4), source hash (8), payload size (8), checksum (8).
constexpr std::size_t kHashAt = 12, kSizeAt = 20, kHeaderSize = 36;

volatile double sink;

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "loadRoadmap accepted a roadmap with %s\n", what);
  std::abort();
}

bool validNode(const LabeledRoadmap& rm, int v) { return v >= 0 && v < rm.nodeCount(); }

// Follows every index the A* search, the planners and the micro-benchmarks follow.
void walk(const LabeledRoadmap& rm) {
  double sum = 0.0;
  require(rm.dof == kDof && validNode(rm, rm.home_node), "a bad dof or home node");
  sum += rm.node(rm.home_node).sum();
  for (int v = 0; v < rm.nodeCount(); ++v) {
    require(rm.offsets[v] >= 0 && rm.offsets[v] <= rm.offsets[v + 1], "decreasing offsets");
    for (int h = rm.offsets[v]; h < rm.offsets[v + 1]; ++h) {
      const int e = rm.edge_of[h];
      require(validNode(rm, rm.targets[h]), "an edge to a missing node");
      sum += rm.node(rm.targets[h])[0] + rm.edge_length[e] + rm.holdable[e] + rm.half_transit[h].count() +
             rm.half_transfer[h].count() + rm.edges[e].first + rm.edges[e].second;
    }
  }
  for (const auto& [a, b] : rm.edges) require(validNode(rm, a) && validNode(rm, b), "an edge to a missing node");
  require(rm.pregrasp_node.size() == rm.cell_grasps.size(), "pre-grasp nodes for other cells");
  for (std::size_t c = 0; c < rm.cell_grasps.size(); ++c) {
    const std::vector<Grasp>& grasps = rm.cell_grasps[c].grasps;
    require(rm.pregrasp_node[c].size() == grasps.size(), "pre-grasp nodes for other grasps");
    for (std::size_t g = 0; g < grasps.size(); ++g) {
      require(validNode(rm, rm.pregrasp_node[c][g]), "a missing pre-grasp node");
      require(
          grasps[g].q_grasp.size() == kDof && grasps[g].q_lifted.size() == kDof && grasps[g].q_pregrasp.size() == kDof,
          "a grasp of another dof");
      sum += rm.node(rm.pregrasp_node[c][g])[0] + grasps[g].q_grasp.sum();
    }
  }
  sink = sum;
}

void load(const std::string& bytes, uint64_t hash) {
  // A buffer of the input's exact size, so that AddressSanitizer sees a read one byte past it.
  const std::vector<char> exact(bytes.begin(), bytes.end());
  LabeledRoadmap rm;
  std::string why;
  if (loadRoadmap(exact.data(), exact.size(), "fuzz.bin", hash, kDof, rm, why)) {
    walk(rm);
  } else if (why.empty()) {
    std::fprintf(stderr, "loadRoadmap refused without a reason\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  // Take the input's own source hash, so that inputs get past the staleness check.
  uint64_t hash = 0;
  if (size >= kHashAt + sizeof hash) std::memcpy(&hash, data + kHashAt, sizeof hash);
  load(bytes, hash);
  // Once more with the payload size the header gives made right, so that mutations of the
  // payload get past the size check.
  if (size >= kHeaderSize) {
    const uint64_t payload = size - kHeaderSize;
    bytes.replace(kSizeAt, sizeof payload, reinterpret_cast<const char*>(&payload), sizeof payload);
    load(bytes, hash);
  }
  return 0;
}
