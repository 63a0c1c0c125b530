#include "shelf_rearrangement/task/buffer_bound.h"

namespace shelf {

bool BufferBound::clear(const std::vector<GraspBlockers>& grasps, uint32_t at_start, uint32_t at_goal) {
  for (const GraspBlockers& g : grasps)
    if (!(g.at_start & at_start) && !(g.at_goal & at_goal)) return true;
  return false;
}

uint32_t BufferBound::state(const Arrangement& a) const {
  uint32_t s = 0;
  for (int k = 0; k < n_; ++k) {
    const uint32_t digit = a.where[k] == goal_.where[k] ? kG : a.where[k] == start_.where[k] ? kS : kB;
    s += digit * pow3_[static_cast<std::size_t>(k)];
  }
  return s;
}

void BufferBound::masks(uint32_t s, uint32_t& at_start, uint32_t& at_goal) const {
  at_start = at_goal = 0;
  for (int k = 0; k < n_; ++k, s /= 3) {
    if (s % 3 == kS) at_start |= 1u << k;
    if (s % 3 == kG) at_goal |= 1u << k;
  }
}

void BufferBound::build(MoveOracle& oracle, const Arrangement& start, const Arrangement& goal,
                        const Deadline& deadline) {
  cost_.clear();
  n_ = start.count;
  if (n_ > kMaxObjects) return;
  start_ = start;
  goal_ = goal;
  pow3_.assign(static_cast<std::size_t>(n_) + 1, 1);
  for (int k = 1; k <= n_; ++k) pow3_[static_cast<std::size_t>(k)] = 3 * pow3_[static_cast<std::size_t>(k) - 1];

  // Per grasp, the objects that block it from their goals (its cells) and from their starts.
  auto blockers = [&](int object, int16_t where) {
    const std::vector<CellMask> cells = oracle.graspCells(object, where);
    const std::vector<uint32_t> starts = oracle.graspStartBlockers(object, where);
    std::vector<GraspBlockers> out(cells.size());
    for (std::size_t g = 0; g < cells.size(); ++g) {
      out[g].at_start = g < starts.size() ? starts[g] : 0u;
      for (int j = 0; j < n_; ++j) {
        if (j == object) continue;
        if (cells[g].test(static_cast<std::size_t>(goal.where[j]))) out[g].at_goal |= 1u << j;
        if (start.where[j] >= 0 && cells[g].test(static_cast<std::size_t>(start.where[j]))) out[g].at_start |= 1u << j;
      }
    }
    return out;
  };
  at_start_.assign(static_cast<std::size_t>(n_), {});
  at_goal_.assign(static_cast<std::size_t>(n_), {});
  // The start blockers take exact checks: tens of milliseconds an object.
  for (int k = 0; k < n_; ++k) {
    if (deadline.expired()) return;
    at_start_[static_cast<std::size_t>(k)] = blockers(k, start.where[k]);
    if (deadline.expired()) return;
    at_goal_[static_cast<std::size_t>(k)] = blockers(k, goal.where[k]);
  }

  // Backwards from the goal: a popped state s with cost d gives each predecessor p (one object
  // o in another place, the move p -> s allowed) the cost d + (buffer visits of that move). The
  // move's condition is on the other objects, which are the same in p and s.
  std::vector<uint8_t> cost(pow3_[static_cast<std::size_t>(n_)], kUnreachable);
  uint32_t goal_state = 0;
  for (int k = 0; k < n_; ++k) goal_state += kG * pow3_[static_cast<std::size_t>(k)];
  cost[goal_state] = 0;
  std::vector<std::vector<uint32_t>> buckets(1, std::vector<uint32_t>{goal_state});
  long pops = 0;
  for (std::size_t d = 0; d < buckets.size(); ++d) {
    for (std::size_t i = 0; i < buckets[d].size(); ++i) {
      if ((++pops & 4095) == 0 && deadline.expired()) return;
      const uint32_t s = buckets[d][i];
      if (cost[s] != d) continue;  // reached more cheaply already
      uint32_t at_start = 0, at_goal = 0;
      masks(s, at_start, at_goal);
      for (int o = 0; o < n_; ++o) {
        const uint32_t bit = 1u << o, pow = pow3_[static_cast<std::size_t>(o)];
        if (at_start & bit) continue;  // nothing moves back to its start
        const uint32_t digit = at_goal & bit ? kG : kB;
        const uint32_t others_start = at_start & ~bit, others_goal = at_goal & ~bit;
        const bool goal_clear = clear(at_goal_[static_cast<std::size_t>(o)], others_start, others_goal);
        const bool start_clear = clear(at_start_[static_cast<std::size_t>(o)], others_start, others_goal);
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
  cost_ = std::move(cost);
}

int BufferBound::remaining(const Arrangement& a) const { return available() ? cost_[state(a)] : 0; }

uint32_t BufferBound::optimalBufferMoves(const Arrangement& a) const {
  if (!available()) return 0;
  const uint32_t s = state(a);
  const int h = cost_[s];
  if (h == 0 || h == kUnreachable) return 0;
  uint32_t at_start = 0, at_goal = 0;
  masks(s, at_start, at_goal);
  uint32_t out = 0;
  for (int o = 0; o < n_; ++o) {
    const uint32_t bit = 1u << o;
    if (!(at_start & bit)) continue;
    const uint32_t buffered = s + (kB - kS) * pow3_[static_cast<std::size_t>(o)];
    if (cost_[buffered] + 1 == h && clear(at_start_[static_cast<std::size_t>(o)], at_start & ~bit, at_goal)) out |= bit;
  }
  return out;
}

}  // namespace shelf
