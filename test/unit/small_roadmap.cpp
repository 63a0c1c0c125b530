#include "small_roadmap.h"

#include <cstdlib>
#include <iostream>

#include "test_support.h"

namespace shelf::test {

// The default config with its sample count replaced after loading, so that the tests do not
// depend on the value the config file gives.
const Config& smallConfig() {
  static const Config c = [] {
    Config small = config();
    small.roadmap.nodes = kSmallRoadmapNodes;
    return small;
  }();
  return c;
}

// SHELF_TEST_SMALL_ROADMAP_CACHE names a cache kept between runs (for quick iterations);
// otherwise the run's temporary folder, so every run builds it afresh.
std::string smallRoadmapCachePath() {
  const char* keep = std::getenv("SHELF_TEST_SMALL_ROADMAP_CACHE");
  return keep && *keep ? std::string(keep) : tempPath("small_roadmap.bin");
}

namespace {
struct Built {
  LabeledRoadmap roadmap;
  RoadmapBuildInfo info;
};
const Built& built() {
  static const Built b = [] {
    Built out;
    out.roadmap =
        loadOrBuildRoadmap(smallConfig().roadmapInputs(), robot(), smallRoadmapCachePath(), false, 0, {}, out.info);
    std::cerr << "[small roadmap] " << out.roadmap.nodeCount() << " nodes, " << out.roadmap.edgeCount() << " edges, "
              << out.info.seconds << " s\n";
    return out;
  }();
  return b;
}
}  // namespace

const LabeledRoadmap& smallRoadmap() { return built().roadmap; }
const RoadmapBuildInfo& smallRoadmapInfo() { return built().info; }

}  // namespace shelf::test
