#include "shelf_rearrangement/task/perts.h"

#include <chrono>
#include <cmath>
#include <utility>

namespace shelf {

Perts::Perts(const Scene& scene, const Instance& instance, MoveOracle& oracle, MonotoneSolver& local,
             PertsOptions options)
    : scene_(scene), instance_(instance), oracle_(oracle), local_(local), options_(options), rng_(options.seed) {}

std::vector<int> Perts::bufferCells(const Arrangement& a, const Arrangement& goal, int object) const {
  CellMask blocked = occupiedCells(scene_, instance_, a, object);
  for (int k = 0; k < goal.count; ++k)
    if (goal.where[k] >= 0) blocked.set(static_cast<std::size_t>(goal.where[k]));
  const double min_dist = 2.0 * scene_.object_radius - 1e-9;  // touching is fine, overlap is not
  std::vector<int> cells;
  for (int c = 0; c < scene_.grid.size(); ++c) {
    if (blocked.test(static_cast<std::size_t>(c))) continue;
    const Eigen::Vector2d p = scene_.grid.center(c);
    bool clear = true;
    for (int k = 0; k < a.count && clear; ++k)
      if (k != object && (positionOf(scene_, instance_, a, k) - p).norm() < min_dist) clear = false;
    if (clear) cells.push_back(c);
  }
  return cells;
}

int Perts::selectNode(const Arrangement& goal) {
  // Nodes grouped by perturbation level (std::map: deterministic order), updated incrementally
  // with the nodes added since the last call.
  for (; scanned_ < tree_.size(); ++scanned_)
    if (tree_.node(scanned_).arrangement != goal) by_level_[tree_.node(scanned_).level].push_back(scanned_);
  if (by_level_.empty()) return -1;
  const std::vector<int>* g = nullptr;
  int chosen = -1;
  for (const auto& [level, nodes] : by_level_)
    if (attempts_[level] < static_cast<long>(options_.attempts_per_node) * static_cast<long>(nodes.size())) {
      g = &nodes;
      chosen = level;
      break;
    }
  if (!g) {
    const int lowest = by_level_.begin()->first;
    std::vector<double> weights;
    std::vector<std::pair<int, const std::vector<int>*>> groups;
    for (const auto& [level, nodes] : by_level_) {
      weights.push_back(std::pow(options_.level_decay, level - lowest));
      groups.push_back({level, &nodes});
    }
    std::discrete_distribution<int> pick_level(weights.begin(), weights.end());
    const auto& pick = groups[static_cast<std::size_t>(pick_level(rng_))];
    chosen = pick.first;
    g = pick.second;
  }
  ++attempts_[chosen];
  std::uniform_int_distribution<std::size_t> pick(0, g->size() - 1);
  return (*g)[pick(rng_)];
}

PertsResult Perts::solve(const Arrangement& start, const Arrangement& goal, const JointVector& q_start,
                         const Deadline& deadline) {
  const auto t0 = std::chrono::steady_clock::now();
  PertsResult res;
  tree_.clear();
  by_level_.clear();
  attempts_.clear();
  scanned_ = 0;
  rng_.seed(options_.seed);
  const int root = tree_.addRoot(start, q_start, 0);
  auto absorb = [&](const SolveResult& r) {
    res.moves_tried += r.moves_tried;
    res.pruned_moves += r.pruned_moves;
    res.nodes_expanded += r.nodes_expanded;
    ++res.local_solves;
  };

  SolveResult r = local_.solve(tree_, root, goal, deadline);
  absorb(r);
  int goal_node = r.solved ? r.goal_node : -1;

  while (goal_node < 0 && !deadline.expired()) {
    if (options_.max_perturbations > 0 && res.perturbations >= options_.max_perturbations) break;
    const int sel = selectNode(goal);
    if (sel < 0) break;
    const Arrangement cur = tree_.node(sel).arrangement;
    // PerturbNode: a random object not at its goal to a random free buffer cell.
    std::vector<int> movable;
    for (int k = 0; k < cur.count; ++k)
      if (cur.where[k] != goal.where[k]) movable.push_back(k);
    if (movable.empty()) continue;
    const int obj = movable[std::uniform_int_distribution<std::size_t>(0, movable.size() - 1)(rng_)];
    const std::vector<int> cells = bufferCells(cur, goal, obj);
    if (cells.empty()) continue;
    const int cell = cells[std::uniform_int_distribution<std::size_t>(0, cells.size() - 1)(rng_)];
    Arrangement pert = cur;
    pert.where[obj] = static_cast<int16_t>(cell);
    if (tree_.contains(pert)) continue;  // explored already
    Motion m;
    ++res.perturbation_attempts;
    ++res.moves_tried;
    const JointVector q = tree_.node(sel).q;
    if (!oracle_.move(cur, obj, static_cast<int16_t>(cell), q, deadline, m)) continue;
    m.object = obj;
    m.from = cur.where[obj];
    m.to = static_cast<int16_t>(cell);
    const int pnode = tree_.add(sel, pert, std::move(m), tree_.node(sel).level + 1);
    ++res.perturbations;
    r = local_.solve(tree_, pnode, goal, deadline);
    absorb(r);
    if (r.solved) goal_node = r.goal_node;
  }

  res.nodes = tree_.size();
  if (goal_node >= 0) {
    res.solved = true;
    res.solution = tree_.traceBack(goal_node);
    int to_move = 0;
    for (int k = 0; k < start.count; ++k)
      if (start.where[k] != goal.where[k]) ++to_move;
    res.buffers = static_cast<int>(res.solution.motions.size()) - to_move;
  } else {
    res.timed_out = deadline.expired();
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace shelf
