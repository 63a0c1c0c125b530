#pragma once
// A small labeled roadmap shared by the roadmap and planner tests: the default config with
// `roadmap.nodes` 300 and its cache in the run's temporary folder, built once per test-binary
// run (~15-20 s, dominated by the 147 cells' grasps). Never the default, full-size one.
#include <string>

#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/task/config.h"

namespace shelf::test {

constexpr int kSmallRoadmapNodes = 300;

// The config the small roadmap is built from (the default one, roadmap.nodes = 300).
const Config& smallConfig();
// Built on first use (all cores) and cached at smallRoadmapCachePath().
const LabeledRoadmap& smallRoadmap();
const RoadmapBuildInfo& smallRoadmapInfo();
// The run's temporary folder, or $SHELF_TEST_SMALL_ROADMAP_CACHE when set.
std::string smallRoadmapCachePath();

}  // namespace shelf::test
