// `rearrange roadmap`: build or load the labeled roadmap.
#include <iostream>

#include "cli.h"
#include "shelf_rearrangement/roadmap/labeled_roadmap.h"

namespace shelf::cli {
namespace {

const char* kUsage =
    "rearrange roadmap [--scene FILE] [--cache FILE] [--nodes N] [--threads T] [--rebuild] [--json]\n"
    "  Loads the cached labeled roadmap when it matches the scene, robot and parameters, else\n"
    "  builds it (on all cores, with progress on stderr) and caches it. --nodes overrides\n"
    "  roadmap.nodes; the cache defaults to roadmap.cache_dir/roadmap_<hash>.bin, one file per\n"
    "  roadmap the scene files ask for.";

int run(int argc, char** argv) {
  const Args args(argc, argv, {"scene", "cache", "nodes", "threads"}, {"rebuild", "json"});
  const Context ctx = loadContext(args);
  RoadmapBuildInfo info;
  const LabeledRoadmap rm =
      loadOrBuildRoadmap(ctx.config.roadmapInputs(), ctx.robot,
                         args.text("cache", defaultCachePath(ctx.config.roadmapInputs(), *ctx.robot)),
                         args.flag("rebuild"), args.integer("threads", 0), Progress::stderrSink(), info);
  long holdable = 0;
  for (uint8_t h : rm.holdable) holdable += h;
  if (args.flag("json")) {
    std::cout << Json()
                     .add("nodes", rm.nodeCount())
                     .add("edges", rm.edgeCount())
                     .add("holdable_edges", holdable)
                     .add("build_seconds", info.loaded_from_cache ? 0.0 : info.seconds)
                     .add("load_seconds", info.loaded_from_cache ? info.seconds : 0.0)
                     .add("loaded_from_cache", info.loaded_from_cache)
                     .add("cache_path", info.cache_path)
                     .str()
              << "\n";
  } else {
    std::cout << (info.loaded_from_cache ? "loaded " : "built ") << rm.nodeCount() << " nodes, " << rm.edgeCount()
              << " edges (" << holdable << " passable with an object in hand) in " << info.seconds << " s\n"
              << "cache: " << info.cache_path << "\n";
  }
  return 0;
}

const Register kRoadmap({"roadmap", "build or load the labeled roadmap", kUsage, run});

}  // namespace
}  // namespace shelf::cli
