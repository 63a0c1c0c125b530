#include "shelf_rearrangement/grasps/grasp_set.h"

#include <chrono>
#include <cmath>

namespace shelf {

Eigen::Isometry3d GraspGenerator::toolTarget(const Eigen::Vector2d& xy, double yaw, double back, double up) const {
  return graspToolPose(world_.scene(), grasp_, xy, yaw, back, up);
}

bool GraspGenerator::solveIk(const Eigen::Isometry3d& target, const JointVector& seed, std::mt19937_64& rng,
                             int restarts, JointVector& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = world_.kinematics().solve(target, seed, rng, out, restarts);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++ik_calls_;
  ik_millis_.push_back(ms);
  return ok;
}

bool GraspGenerator::sweep(const JointVector& from, const JointVector& to, bool holding, MotionChecker::Statics statics,
                           CellMask& arm, CellMask& held_cells) {
  const double margin = checker_.settings().safety_margin;
  const int n = checker_.segments(from, to);
  for (int i = 0; i <= n; ++i) {
    // Against the shelf and the arm alone: the objects are what the cells are found for.
    if (!checker_.configurationValid(from + (to - from) * (static_cast<double>(i) / n), StandingObjects(), holding,
                                     statics))
      return false;
    arm |= world_.armCells(margin);
    if (holding) held_cells |= world_.heldCells(margin);
  }
  return true;
}

PositionGrasps GraspGenerator::generate(const Eigen::Vector2d& xy, unsigned seed) {
  return generateSeeded(xy, seed, nullptr, Deadline::never());
}

PositionGrasps GraspGenerator::generateAmong(const Eigen::Vector2d& xy, unsigned seed,
                                             const std::vector<PositionGrasps>& cells, const Deadline& deadline) {
  const CellGrid& grid = world_.scene().grid;
  // The 2 x 2 block of cells whose centres surround xy (fewer at the grid's edge).
  std::vector<const PositionGrasps*> around;
  const Eigen::Vector2d rc = (xy - grid.origin()) / grid.step();
  const int r0 = static_cast<int>(std::floor(rc.x())), c0 = static_cast<int>(std::floor(rc.y()));
  for (int r = r0; r <= r0 + 1; ++r)
    for (int c = c0; c <= c0 + 1; ++c)
      if (r >= 0 && r < grid.rows() && c >= 0 && c < grid.cols()) around.push_back(&cells[grid.index(r, c)]);
  PositionGrasps out = generateSeeded(xy, seed, &around, deadline);
  // No grasp at all would make the instance unsolvable: that answer only from the full search.
  return out.grasps.empty() ? generateSeeded(xy, seed, nullptr, deadline) : out;
}

PositionGrasps GraspGenerator::generateSeeded(const Eigen::Vector2d& xy, unsigned seed,
                                              const std::vector<const PositionGrasps*>* around,
                                              const Deadline& deadline) {
  const Scene& s = world_.scene();
  PositionGrasps out;
  out.xy = xy;
  out.cell = s.grid.cellAt(xy, 1e-6);
  out.footprint = s.grid.overlapping(xy, s.object_radius);
  std::mt19937_64 rng(seed);
  int unreachable = 0, blocked = 0;
  JointVector hint = world_.kinematics().robot().home();
  std::vector<JointVector> seeds;
  for (double yaw : grasp_.approach_yaws) {
    // IK may land on an arm posture that hits the shelf while another posture reaches the same
    // pose cleanly, so each attempt starts from a new seed: the last success, then random ones.
    // Between grid cells, the postures of this yaw's grasps at the cells around take the place
    // of both: the random restarts are most of the cost where no grasp exists.
    seeds.clear();
    if (around)
      for (const PositionGrasps* p : *around)
        for (const Grasp& g : p->grasps)
          if (g.yaw == yaw) seeds.push_back(g.q_grasp);
    if (seeds.empty()) seeds.push_back(hint);
    const int attempts = static_cast<int>(seeds.size()) + (around ? 0 : world_.kinematics().settings().restarts);
    // Between grid cells the first valid posture is taken: the seeds are the postures chosen
    // at the cells around.
    const int wanted = around ? 1 : grasp_.postures;
    bool reached = false;
    int found = 0;
    Grasp best;
    std::size_t best_touched = 0;  // cells best's motions touch, arm and held object
    // The full search's random restarts take up to a second where no grasp exists.
    for (int attempt = 0; attempt < attempts && found < wanted && !deadline.expired(); ++attempt) {
      Grasp g;
      g.yaw = yaw;
      const JointVector seed_q = attempt < static_cast<int>(seeds.size())
                                     ? seeds[static_cast<std::size_t>(attempt)]
                                     : uniformConfiguration(world_.kinematics().robot(), rng);
      if (!solveGrasp(xy, seed_q, rng, g)) continue;
      reached = true;
      if (!labelGrasp(out, g)) continue;
      const std::size_t touched = (g.allCells() | g.holding_cells).count();
      if (found++ == 0 || touched < best_touched) {
        best = g;
        best_touched = touched;
      }
    }
    if (found > 0) {
      hint = best.q_grasp;
      out.grasps.push_back(best);
    } else {
      (reached ? blocked : unreachable)++;
    }
  }
  if (out.grasps.empty()) out.failure = blocked > 0 ? "shelf (wall or ceiling) in the way" : "out of reach";
  return out;
}

bool GraspGenerator::solveGrasp(const Eigen::Vector2d& xy, const JointVector& seed_q, std::mt19937_64& rng, Grasp& g) {
  // Each pose from the one before: the motions between them stay short.
  return solveIk(toolTarget(xy, g.yaw, 0.0), seed_q, rng, 0, g.q_grasp) &&
         solveIk(toolTarget(xy, g.yaw, 0.0, grasp_.lift_height), g.q_grasp, rng, 0, g.q_lifted) &&
         solveIk(toolTarget(xy, g.yaw, grasp_.pregrasp_distance, grasp_.lift_height), g.q_lifted, rng, 0, g.q_pregrasp);
}

bool GraspGenerator::labelGrasp(const PositionGrasps& at, Grasp& g) {
  using Statics = MotionChecker::Statics;
  CellMask unused;
  if (!sweep(g.q_pregrasp, g.q_lifted, false, Statics::All, g.approach_cells, unused) ||
      !sweep(g.q_lifted, g.q_grasp, false, Statics::All, g.approach_cells, unused) ||
      !sweep(g.q_pregrasp, g.q_lifted, true, Statics::All, unused, g.holding_cells) ||
      !sweep(g.q_lifted, g.q_grasp, true, Statics::AllOnSupport, unused, g.holding_cells))
    return false;
  const double margin = checker_.settings().safety_margin;
  world_.setConfiguration(g.q_grasp);
  g.grasp_cells = world_.armCells(margin) & ~at.footprint;
  world_.setConfiguration(g.q_pregrasp);
  g.pregrasp_cells = world_.armCells(margin) & ~at.footprint;
  g.approach_cells &= ~at.footprint;
  g.holding_cells &= ~at.footprint;
  return true;
}

std::vector<PositionGrasps> GraspGenerator::forAllCells(unsigned seed) {
  const CellGrid& g = world_.scene().grid;
  std::vector<PositionGrasps> all;
  all.reserve(g.size());
  for (int c = 0; c < g.size(); ++c) all.push_back(generate(g.center(c), seed * 7919u + c));
  return all;
}

}  // namespace shelf
