#include "shelf_rearrangement/task/search_tree.h"

#include <algorithm>
#include <utility>

namespace shelf {

void SearchTree::clear() {
  nodes_.clear();
  index_.clear();
  revisit_at_lower_levels_ = false;
}

int SearchTree::addRoot(const Arrangement& a, const JointVector& q, int level) {
  SearchNode n;
  n.arrangement = a;
  n.q = q;
  n.level = level;
  nodes_.push_back(std::move(n));
  const int id = size() - 1;
  index_.emplace(a, id);
  return id;
}

int SearchTree::add(int parent, const Arrangement& a, Motion motion, int level) {
  SearchNode n;
  n.arrangement = a;
  const SearchNode& p = node(parent);
  const bool has_end = !motion.segments.empty() && !motion.segments.back().waypoints.empty();
  n.q = has_end ? motion.end() : p.q;
  n.parent = parent;
  n.depth = p.depth + 1;
  n.level = level;
  n.motion = std::move(motion);
  nodes_.push_back(std::move(n));
  const int id = size() - 1;
  // The memo keeps the node of lowest level (the first among equals).
  const auto [it, added] = index_.emplace(a, id);
  if (!added && level < node(it->second).level) it->second = id;
  return id;
}

int SearchTree::find(const Arrangement& a) const {
  auto it = index_.find(a);
  return it == index_.end() ? -1 : it->second;
}

std::vector<int> SearchTree::pathTo(int n) const {
  std::vector<int> path;
  for (int i = n; i >= 0; i = node(i).parent) path.push_back(i);
  std::reverse(path.begin(), path.end());
  return path;
}

Solution SearchTree::traceBack(int n) const {
  Solution s;
  const std::vector<int> path = pathTo(n);
  for (std::size_t k = 1; k < path.size(); ++k) s.motions.push_back(node(path[k]).motion);
  return s;
}

uint32_t atGoalMask(const Arrangement& a, const Arrangement& goal) {
  uint32_t m = 0;
  for (int k = 0; k < a.count; ++k)
    if (a.where[k] == goal.where[k]) m |= (1u << k);
  return m;
}

}  // namespace shelf
