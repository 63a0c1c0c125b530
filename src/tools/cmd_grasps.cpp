// `rearrange grasps`: grasp coverage of the candidate grid.
#include <iomanip>
#include <iostream>

#include "cli.h"
#include "shelf_rearrangement/bench/statistics.h"
#include "shelf_rearrangement/grasps/grasp_set.h"

namespace shelf::cli {
namespace {

const char* kUsage =
    "rearrange grasps [--scene FILE] [--seed K] [--json]\n"
    "  Generates the side grasps of all grid cells and reports coverage: cells with a grasp,\n"
    "  grasps in all, the cells without one and why, and the median IK time.";

int run(int argc, char** argv) {
  const Args args(argc, argv, {"scene", "seed"}, {"json"});
  const Context ctx = loadContext(args);
  const Config& c = ctx.config;
  CollisionWorld world(c.scene, ctx.robot, c.ik);
  GraspGenerator generator(world, c.grasp, c.collision);
  const std::vector<PositionGrasps> cells = generator.forAllCells(args.integer("seed", c.roadmap.seed));
  int covered = 0, total = 0;
  std::string missing = "[";
  for (const PositionGrasps& p : cells) {
    total += static_cast<int>(p.grasps.size());
    if (!p.grasps.empty()) {
      ++covered;
      continue;
    }
    if (missing.size() > 1) missing += ", ";
    std::ostringstream m;
    m << std::setprecision(4) << "{\"cell\": " << p.cell << ", \"x\": " << p.xy.x() << ", \"y\": " << p.xy.y()
      << ", \"why\": " << Json::quote(p.failure) << "}";
    missing += m.str();
  }
  missing += "]";
  const int n = static_cast<int>(cells.size());
  const double ik_ms = median(generator.ikMillis());
  if (args.flag("json")) {
    std::cout << Json()
                     .add("cells", n)
                     .add("cells_with_grasp", covered)
                     .add("grasps_total", total)
                     .add("grasps_per_cell_mean", static_cast<double>(total) / n)
                     .add("ik_ms_median", ik_ms)
                     .add("ik_calls", static_cast<int>(generator.ikCalls()))
                     .addRaw("cells_without_grasp", missing)
                     .str()
              << "\n";
  } else {
    std::cout << "cells with a grasp: " << covered << " / " << n << "\n"
              << "grasps in all:      " << total << " (" << std::setprecision(3) << static_cast<double>(total) / n
              << " per cell)\n"
              << "IK solve median:    " << ik_ms << " ms over " << generator.ikCalls() << " solves\n";
    for (const PositionGrasps& p : cells)
      if (p.grasps.empty())
        std::cout << "  no grasp at cell " << p.cell << " (row " << c.scene.grid.rowOf(p.cell) << ", col "
                  << c.scene.grid.colOf(p.cell) << ", x " << p.xy.x() << ", y " << p.xy.y() << "): " << p.failure
                  << "\n";
  }
  return 0;
}

const Register kGrasps({"grasps", "grasp coverage of the candidate grid", kUsage, run});

}  // namespace
}  // namespace shelf::cli
