#include "shelf_rearrangement/task/invalidity_detector.h"

#include <algorithm>

namespace shelf {
namespace {

bool subsetOf(uint32_t a, uint32_t b) { return (a & ~b) == 0; }

// Removes duplicates and every set that is a strict superset of another one.
void keepMinimal(std::vector<uint32_t>& v) {
  std::sort(v.begin(), v.end(), [](uint32_t a, uint32_t b) {
    const int pa = __builtin_popcount(a), pb = __builtin_popcount(b);
    return pa != pb ? pa < pb : a < b;
  });
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::vector<uint32_t> kept;
  kept.reserve(v.size());
  for (uint32_t s : v) {
    bool dominated = false;
    for (uint32_t k : kept)
      if (subsetOf(k, s)) {
        dominated = true;
        break;
      }
    if (!dominated) kept.push_back(s);
  }
  v.swap(kept);
}

}  // namespace

bool InvalidityDetector::minimalHittingSets(const std::vector<uint32_t>& sets, int max_sets,
                                            std::vector<uint32_t>& out) {
  out.clear();
  if (sets.empty()) return false;
  for (uint32_t s : sets)
    if (s == 0) return false;  // a grasp no goal-placed object blocks: no constraint
  // The hitting sets of a family are those of its minimal members: drop supersets first.
  std::vector<uint32_t> family = sets;
  keepMinimal(family);
  // Berge's algorithm: Tr(H + E) = min{ h | {e} : h in Tr(H), e in E } (h kept as is if it
  // already hits E), minimised after each step.
  std::vector<uint32_t> cur{0u}, next;
  for (uint32_t e : family) {
    next.clear();
    for (uint32_t h : cur) {
      if (h & e) {
        next.push_back(h);
        continue;
      }
      for (uint32_t rest = e; rest; rest &= rest - 1) next.push_back(h | (rest & (~rest + 1)));
    }
    if (static_cast<int>(next.size()) > 4 * max_sets) return false;
    keepMinimal(next);
    if (static_cast<int>(next.size()) > max_sets) return false;
    cur.swap(next);
  }
  out = cur;
  return true;
}

void InvalidityDetector::build(MoveOracle& oracle, const Arrangement& root, const Arrangement& goal) {
  n_ = root.count;
  sets_.assign(static_cast<std::size_t>(n_), {});
  by_object_.assign(static_cast<std::size_t>(n_), {});
  stats_ = Stats{};
  if (!(goal == cached_goal_)) {
    grasp_cache_.clear();
    cached_goal_ = goal;
  }
  // cell -> object whose goal it is
  std::vector<int> goal_owner;
  for (int j = 0; j < n_; ++j) {
    const int g = goal.where[j];
    if (g < 0) continue;
    if (static_cast<int>(goal_owner.size()) <= g) goal_owner.resize(static_cast<std::size_t>(g) + 1, -1);
    goal_owner[static_cast<std::size_t>(g)] = j;
  }
  auto collidingSets = [&](int i, int16_t where, std::vector<uint32_t>& out) {
    out.clear();
    auto key = std::make_pair(i, where);
    auto it = grasp_cache_.find(key);
    if (it == grasp_cache_.end()) {
      ++stats_.grasp_queries;
      it = grasp_cache_.emplace(key, oracle.graspCells(i, where)).first;
    }
    for (const CellMask& cells : it->second) {
      uint32_t c = 0;
      for (std::size_t cell = 0; cell < goal_owner.size() && cell < cells.size(); ++cell)
        if (cells.test(cell) && goal_owner[cell] >= 0 && goal_owner[cell] != i) c |= 1u << goal_owner[cell];
      out.push_back(c);
    }
  };

  std::vector<uint32_t> grasp_sets, hitting;
  for (int i = 0; i < n_; ++i) {
    if (root.where[i] == goal.where[i]) continue;  // already placed: never moves again
    std::vector<uint32_t>& mine = sets_[static_cast<std::size_t>(i)];
    const int16_t sides[2] = {root.where[i], goal.where[i]};  // pick at current, place at goal
    for (int16_t where : sides) {
      collidingSets(i, where, grasp_sets);
      if (grasp_sets.empty()) continue;  // no grasp reported: leave it to the motion layer
      if (std::any_of(grasp_sets.begin(), grasp_sets.end(), [](uint32_t s) { return s == 0; }))
        continue;  // some grasp is never blocked by goal-placed objects: no constraint
      if (!minimalHittingSets(grasp_sets, max_sets_, hitting)) {
        ++stats_.fallbacks;
        continue;
      }
      mine.insert(mine.end(), hitting.begin(), hitting.end());
    }
    keepMinimal(mine);
    stats_.constraint_sets += static_cast<long>(mine.size());
    for (uint32_t c : mine)
      for (uint32_t rest = c; rest; rest &= rest - 1) {
        const int o = __builtin_ctz(rest);
        by_object_[static_cast<std::size_t>(o)].push_back({c, i});
      }
  }
}

bool InvalidityDetector::invalidMove(int object, uint32_t at_goal_mask) const {
  if (object < 0 || object >= n_) return false;
  const uint32_t after = at_goal_mask | (1u << object);
  for (const Constraint& k : by_object_[static_cast<std::size_t>(object)])
    if (!(after & (1u << k.unmoved)) && subsetOf(k.must_be_at_goal, after)) return true;
  return false;
}

bool InvalidityDetector::doomed(uint32_t at_goal_mask) const {
  for (int i = 0; i < n_; ++i) {
    if (at_goal_mask & (1u << i)) continue;
    for (uint32_t c : sets_[static_cast<std::size_t>(i)])
      if (subsetOf(c, at_goal_mask)) return true;
  }
  return false;
}

}  // namespace shelf
