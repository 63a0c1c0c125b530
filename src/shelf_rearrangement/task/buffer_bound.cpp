#include "shelf_rearrangement/task/buffer_bound.h"

#include <algorithm>

namespace shelf {

bool BufferBound::clear(const std::vector<GraspBlockers>& grasps, uint32_t at_start, uint32_t at_goal) {
  for (const GraspBlockers& g : grasps)
    if (!(g.at_start & at_start) && !(g.at_goal & at_goal)) return true;
  return false;
}

std::vector<BufferBound::GraspBlockers> BufferBound::withoutDominated(std::vector<GraspBlockers> grasps) {
  // A grasp blocked by a superset of another's blockers is clear only when that one is too.
  // Fewest blockers first, so that a kept grasp is never dominated by a later one.
  std::sort(grasps.begin(), grasps.end(), [](const GraspBlockers& a, const GraspBlockers& b) {
    return __builtin_popcount(a.at_goal) + __builtin_popcount(a.at_start) <
           __builtin_popcount(b.at_goal) + __builtin_popcount(b.at_start);
  });
  std::vector<GraspBlockers> kept;
  for (const GraspBlockers& g : grasps) {
    bool dominated = false;
    for (const GraspBlockers& k : kept)
      dominated = dominated || ((k.at_goal & ~g.at_goal) == 0 && (k.at_start & ~g.at_start) == 0);
    if (!dominated) kept.push_back(g);
  }
  return kept;
}

uint32_t BufferBound::Group::state(const Arrangement& a, const Arrangement& start, const Arrangement& goal) const {
  uint32_t s = 0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const int k = members[i];
    const uint32_t digit = a.where[k] == goal.where[k] ? kG : a.where[k] == start.where[k] ? kS : kB;
    s += digit * pow3[i];
  }
  return s;
}

void BufferBound::Group::masks(uint32_t s, uint32_t& at_start, uint32_t& at_goal) const {
  at_start = at_goal = 0;
  for (std::size_t i = 0; i < members.size(); ++i, s /= 3) {
    if (s % 3 == kS) at_start |= 1u << i;
    if (s % 3 == kG) at_goal |= 1u << i;
  }
}

bool BufferBound::Group::solve(const Deadline& deadline) {
  const int n = static_cast<int>(members.size());
  pow3.assign(static_cast<std::size_t>(n) + 1, 1);
  for (int k = 1; k <= n; ++k) pow3[static_cast<std::size_t>(k)] = 3 * pow3[static_cast<std::size_t>(k) - 1];
  // Backwards from the goal: a popped state s with cost d gives each predecessor p (one object
  // o in another place, the move p -> s allowed) the cost d + (buffer visits of that move). The
  // move's condition is on the other objects, which are the same in p and s.
  cost.assign(pow3[static_cast<std::size_t>(n)], kUnreachable);
  uint32_t goal_state = 0;
  for (int k = 0; k < n; ++k) goal_state += kG * pow3[static_cast<std::size_t>(k)];
  cost[goal_state] = 0;
  std::vector<std::vector<uint32_t>> buckets(1, std::vector<uint32_t>{goal_state});
  long pops = 0;
  for (std::size_t d = 0; d < buckets.size(); ++d) {
    for (std::size_t i = 0; i < buckets[d].size(); ++i) {
      if ((++pops & 4095) == 0 && deadline.expired()) return false;
      const uint32_t s = buckets[d][i];
      if (cost[s] != d) continue;  // reached more cheaply already
      uint32_t starts = 0, goals = 0;
      masks(s, starts, goals);
      for (int o = 0; o < n; ++o) {
        const uint32_t bit = 1u << o, pow = pow3[static_cast<std::size_t>(o)];
        if (starts & bit) continue;  // nothing moves back to its start
        const uint32_t digit = goals & bit ? kG : kB;
        const uint32_t others_start = starts & ~bit, others_goal = goals & ~bit;
        const bool goal_clear = clear(at_goal[static_cast<std::size_t>(o)], others_start, others_goal);
        const bool start_clear = clear(at_start[static_cast<std::size_t>(o)], others_start, others_goal);
        auto relax = [&](uint32_t from, uint32_t visits) {
          const uint32_t p = s - digit * pow + from * pow;
          const std::size_t c = d + visits;
          if (c >= cost[p]) return;
          cost[p] = static_cast<uint8_t>(c);
          if (buckets.size() <= c) buckets.resize(c + 1);
          buckets[c].push_back(p);
        };
        if (digit == kG) {
          if (start_clear && goal_clear) relax(kS, 0);
          if (goal_clear) relax(kB, 0);
        } else {  // in a buffer
          if (start_clear) relax(kS, 1);
          if (goal_clear) relax(kG, 2);
        }
      }
    }
    std::vector<uint32_t>().swap(buckets[d]);
  }
  return true;
}

std::vector<std::vector<int>> BufferBound::partition(const std::vector<uint32_t>& deps) {
  const int n = static_cast<int>(deps.size());
  // links[a] bit b: a's grasps depend on b or b's on a.
  std::vector<uint32_t> links(deps);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (deps[static_cast<std::size_t>(b)] >> a & 1u) links[static_cast<std::size_t>(a)] |= 1u << b;
  std::vector<std::vector<int>> groups;
  uint32_t unassigned = n >= 32 ? ~0u : (1u << n) - 1u;
  while (unassigned) {
    // The next component: everything linked to its lowest unassigned object.
    uint32_t component = unassigned & (~unassigned + 1);
    for (uint32_t grown = 0; grown != component;) {
      grown = component;
      for (uint32_t rest = grown; rest; rest &= rest - 1)
        component |= links[static_cast<std::size_t>(__builtin_ctz(rest))] & unassigned;
    }
    unassigned &= ~component;
    exact_ = exact_ && __builtin_popcount(component) <= max_group_;
    // Too large: parts grown greedily, each from its best-linked object, by the object with
    // the most links into the part, so that the links cut (the blockers ignored) are few.
    while (component) {
      auto best = [&](uint32_t candidates, uint32_t into) {
        int chosen = -1, most = -1;
        for (uint32_t rest = candidates; rest; rest &= rest - 1) {
          const int k = __builtin_ctz(rest);
          const int count = __builtin_popcount(links[static_cast<std::size_t>(k)] & into);
          if (count > most) chosen = k, most = count;
        }
        return chosen;
      };
      uint32_t part = 1u << best(component, component);
      while (__builtin_popcount(part) < max_group_ && (component & ~part)) part |= 1u << best(component & ~part, part);
      component &= ~part;
      std::vector<int> members;
      for (uint32_t rest = part; rest; rest &= rest - 1) members.push_back(__builtin_ctz(rest));
      groups.push_back(std::move(members));
    }
  }
  return groups;
}

void BufferBound::build(MoveOracle& oracle, const Arrangement& start, const Arrangement& goal,
                        const Deadline& deadline) {
  available_ = false;
  exact_ = true;
  groups_.clear();
  start_ = start;
  goal_ = goal;
  const int n = start.count;

  // Per grasp, the objects that block it from their goals (its cells) and from their starts.
  auto blockers = [&](int object, int16_t where) {
    const std::vector<CellMask> cells = oracle.graspCells(object, where);
    const std::vector<uint32_t> starts = oracle.graspStartBlockers(object, where);
    std::vector<GraspBlockers> out(cells.size());
    for (std::size_t g = 0; g < cells.size(); ++g) {
      out[g].at_start = g < starts.size() ? starts[g] : 0u;
      for (int j = 0; j < n; ++j) {
        if (j == object) continue;
        if (cells[g].test(static_cast<std::size_t>(goal.where[j]))) out[g].at_goal |= 1u << j;
        if (start.where[j] >= 0 && cells[g].test(static_cast<std::size_t>(start.where[j]))) out[g].at_start |= 1u << j;
      }
    }
    return out;
  };
  std::vector<std::vector<GraspBlockers>> at_start(static_cast<std::size_t>(n)), at_goal(static_cast<std::size_t>(n));
  std::vector<uint32_t> deps(static_cast<std::size_t>(n), 0u);
  // The start blockers take exact checks: tens of milliseconds an object.
  for (int k = 0; k < n; ++k) {
    if (deadline.expired()) return;
    at_start[static_cast<std::size_t>(k)] = blockers(k, start.where[k]);
    if (deadline.expired()) return;
    at_goal[static_cast<std::size_t>(k)] = blockers(k, goal.where[k]);
    for (const auto* list : {&at_start[static_cast<std::size_t>(k)], &at_goal[static_cast<std::size_t>(k)]})
      for (const GraspBlockers& g : *list) deps[static_cast<std::size_t>(k)] |= g.at_start | g.at_goal;
  }

  for (std::vector<int>& members : partition(deps)) {
    Group group;
    group.members = std::move(members);
    // The blockers renumbered into the group; those outside it dropped.
    auto local = [&](uint32_t global) {
      uint32_t out = 0;
      for (std::size_t i = 0; i < group.members.size(); ++i) out |= (global >> group.members[i] & 1u) << i;
      return out;
    };
    for (int k : group.members)
      for (auto [from, to] : {std::pair{&at_start, &group.at_start}, std::pair{&at_goal, &group.at_goal}}) {
        std::vector<GraspBlockers> grasps;
        for (const GraspBlockers& g : (*from)[static_cast<std::size_t>(k)])
          grasps.push_back({local(g.at_goal), local(g.at_start)});
        to->push_back(withoutDominated(std::move(grasps)));
      }
    if (!group.solve(deadline)) {
      groups_.clear();
      return;
    }
    groups_.push_back(std::move(group));
  }
  available_ = true;
}

int BufferBound::largestGroup() const {
  std::size_t most = 0;
  for (const Group& g : groups_) most = std::max(most, g.members.size());
  return static_cast<int>(most);
}

int BufferBound::remaining(const Arrangement& a) const {
  if (!available_) return 0;
  int sum = 0;
  for (const Group& g : groups_) {
    const int c = g.cost[g.state(a, start_, goal_)];
    if (c == kUnreachable) return kUnreachable;
    sum += c;
  }
  return sum;
}

uint32_t BufferBound::optimalBufferMoves(const Arrangement& a) const {
  // The sum is optimal through o's buffer visit exactly when o's group's part is.
  uint32_t out = 0;
  for (const Group& g : groups_) {
    const uint32_t s = g.state(a, start_, goal_);
    const int hg = g.cost[s];
    if (hg == kUnreachable) return 0;
    if (hg == 0) continue;
    uint32_t at_start = 0, at_goal = 0;
    g.masks(s, at_start, at_goal);
    for (std::size_t i = 0; i < g.members.size(); ++i) {
      const uint32_t bit = 1u << i;
      if (!(at_start & bit)) continue;
      const uint32_t buffered = s + (kB - kS) * g.pow3[i];
      if (g.cost[buffered] + 1 == hg && clear(g.at_start[i], at_start & ~bit, at_goal)) out |= 1u << g.members[i];
    }
  }
  return out;
}

}  // namespace shelf
