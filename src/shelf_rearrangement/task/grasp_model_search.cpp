#include "shelf_rearrangement/task/grasp_model_search.h"

#include <algorithm>

namespace shelf {

GraspModelSearch::GraspModelSearch(const Scene& scene, const Instance& instance, MoveOracle& oracle,
                                   const Arrangement& start, const Arrangement& goal, const BufferBound& bound)
    : n_(start.count), goal_(goal), bound_(bound), oracle_(oracle), cur_(start) {
  const int cells = scene.grid.size();
  first_conflict_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(cells), -1);
  places_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(cells + 1), Place());
  start_overlap_.assign(static_cast<std::size_t>(cells), 0u);
  const double min_dist = 2.0 * scene.object_radius - 1e-9;  // touching is fine, overlap is not
  for (int c = 0; c < cells; ++c)
    for (int k = 0; k < n_; ++k)
      if (start.where[k] == Arrangement::kAtStart &&
          (instance.objects[k].start - scene.grid.center(c)).norm() < min_dist)
        start_overlap_[static_cast<std::size_t>(c)] |= 1u << k;
  for (int k = 0; k < n_; ++k)
    start_cells_.push_back(scene.grid.overlapping(instance.objects[k].start, scene.object_radius));
  CellMask goals;
  for (int k = 0; k < n_; ++k)
    if (goal.where[k] >= 0) goals.set(static_cast<std::size_t>(goal.where[k]));
  for (int c = 0; c < cells; ++c)
    if (!goals.test(static_cast<std::size_t>(c))) buffer_cells_.push_back(static_cast<int16_t>(c));
}

const GraspModelSearch::Place& GraspModelSearch::placeOf(int object, int16_t where) {
  const std::size_t slot = static_cast<std::size_t>(object) * (start_overlap_.size() + 1) +
                           static_cast<std::size_t>(where == Arrangement::kAtStart ? start_overlap_.size() : where);
  Place& p = places_[slot];
  if (p.loaded) return p;
  // Read once per (object, position), as the search first needs it: the start blockers take
  // exact checks, so the deadline is looked at first.
  static const Place kUnread;  // no grasp: the move waits for a search with time left
  if (deadline_->expired()) {
    out_of_budget_ = true;
    return kUnread;
  }
  const std::vector<CellMask> cells = oracle_.graspCells(object, where);
  const std::vector<uint32_t> blockers = oracle_.graspStartBlockers(object, where);
  p.first = static_cast<int>(grasps_.size());
  p.count = static_cast<int>(cells.size());
  for (std::size_t g = 0; g < cells.size(); ++g) {
    grasps_.push_back({cells[g], g < blockers.size() ? blockers[g] : 0u});
    p.reach |= cells[g];
  }
  p.loaded = true;
  return p;
}

bool GraspModelSearch::clearGrasp(const Place& p, const CellMask& others_cells, uint32_t others_at_start) const {
  for (int g = p.first; g < p.first + p.count; ++g) {
    const ModelGrasp& m = grasps_[static_cast<std::size_t>(g)];
    if (!(m.start_blockers & others_at_start) && !intersects(m.cells, others_cells)) return true;
  }
  return false;
}

CellMask GraspModelSearch::othersCells(int object) const {
  CellMask others = on_cells_;
  if (cur_.where[object] >= 0) others.reset(static_cast<std::size_t>(cur_.where[object]));
  return others;
}

bool GraspModelSearch::canPick(int object) {
  ++checks_;
  return clearGrasp(placeOf(object, cur_.where[object]), othersCells(object), at_start_ & ~(1u << object));
}

bool GraspModelSearch::canPlace(int object, int16_t to, const CellMask& others_cells) {
  ++checks_;
  const int16_t from = cur_.where[object];
  const uint32_t others_at_start = at_start_ & ~(1u << object);
  if (others_cells.test(static_cast<std::size_t>(to)) ||
      (start_overlap_[static_cast<std::size_t>(to)] & others_at_start))
    return false;
  if (!clearGrasp(placeOf(object, to), others_cells, others_at_start)) return false;
  for (int i = first_conflict_[static_cast<std::size_t>(object) * start_overlap_.size() + static_cast<std::size_t>(to)];
       i >= 0;) {
    const Conflict& c = conflicts_[static_cast<std::size_t>(i)];
    i = c.next;
    if (c.where.where[object] != from) continue;
    bool all = true;
    for (uint32_t bits = c.objects; bits && all; bits &= bits - 1)
      all = cur_.where[__builtin_ctz(bits)] == c.where.where[__builtin_ctz(bits)];
    if (all) return false;
  }
  return true;
}

void GraspModelSearch::learnFailure(const Arrangement& before, int object, int16_t to, const JointVector& q,
                                    const Deadline& deadline, long& moves_tried) {
  Arrangement probe = before;
  uint32_t needed = 0;
  Motion scratch;
  for (int j = 0; j < n_; ++j) {
    if (j == object) continue;
    if (deadline.expired()) return;  // an unfinished reduction proves nothing
    probe.where[j] = Arrangement::kAbsent;
    ++moves_tried;
    if (oracle_.move(probe, object, to, q, deadline, scratch)) {
      if (deadline.expired()) return;
      probe.where[j] = before.where[j];  // needed for the failure: it stays
      needed |= 1u << j;
    } else if (deadline.expired()) {
      return;
    }
  }
  const std::size_t slot = static_cast<std::size_t>(object) * start_overlap_.size() + static_cast<std::size_t>(to);
  conflicts_.push_back({needed, before, first_conflict_[slot]});
  first_conflict_[slot] = static_cast<int>(conflicts_.size()) - 1;
}

uint64_t GraspModelSearch::memoKey(const Arrangement& a) {
  return static_cast<uint64_t>(a.hash()) | 1u;  // never 0, the empty mark
}

std::size_t GraspModelSearch::memoSlot(uint64_t key) const {
  const std::size_t mask = memo_keys_.size() - 1;
  std::size_t i = key & mask;
  while (memo_keys_[i] != 0 && memo_keys_[i] != key) i = (i + 1) & mask;
  return i;
}

void GraspModelSearch::growMemo() {
  std::vector<uint64_t> keys(2 * memo_keys_.size(), 0);
  std::vector<uint8_t> costs(keys.size(), kUnexplored);
  memo_keys_.swap(keys);
  memo_cost_.swap(costs);
  for (std::size_t j = 0; j < keys.size(); ++j) {
    if (keys[j] == 0) continue;
    const std::size_t i = memoSlot(keys[j]);
    memo_keys_[i] = keys[j];
    memo_cost_[i] = costs[j];
  }
}

bool GraspModelSearch::visit(int g) {
  const uint64_t key = memoKey(cur_);
  std::size_t i = memoSlot(key);
  if (memo_keys_[i] != 0) {
    if (memo_cost_[i] <= g) return false;
    memo_cost_[i] = static_cast<uint8_t>(g);
    return true;
  }
  if (2 * (memo_filled_ + 1) > memo_keys_.size()) {
    growMemo();
    i = memoSlot(key);
  }
  memo_keys_[i] = key;
  memo_cost_[i] = static_cast<uint8_t>(g);
  ++memo_filled_;
  return true;
}

void GraspModelSearch::reaches(Reaches& out) {
  for (int k = 0; k < n_; ++k)
    out[static_cast<std::size_t>(k)] = cur_.where[k] == goal_.where[k]
                                           ? CellMask()
                                           : placeOf(k, cur_.where[k]).reach | placeOf(k, goal_.where[k]).reach;
}

void GraspModelSearch::countInTheWay(const Reaches& reach, InTheWay& out) const {
  out.fill(0);
  for (int j = 0; j < n_; ++j)
    for (int16_t c : buffer_cells_)
      out[static_cast<std::size_t>(c)] += reach[static_cast<std::size_t>(j)].test(static_cast<std::size_t>(c));
}

int GraspModelSearch::orderedBufferCells(int object, const Reaches& reach, const InTheWay& in_way,
                                         std::array<int16_t, kMaxCells>& out) const {
  // A buffer on cells no other object's grasps need is never in the way; the search, which
  // stops at its first plan, finds plans sooner (and ones the motion layer carries out more
  // often) trying those first. A counting sort: the counts are at most the object count.
  const CellMask& own = reach[static_cast<std::size_t>(object)];
  auto others = [&](int16_t c) {
    return in_way[static_cast<std::size_t>(c)] - static_cast<int>(own.test(static_cast<std::size_t>(c)));
  };
  std::array<int, kMaxObjects + 2> first{};
  for (int16_t c : buffer_cells_)
    if (c != cur_.where[object]) ++first[static_cast<std::size_t>(others(c)) + 1u];
  for (std::size_t i = 1; i < first.size(); ++i) first[i] += first[i - 1];
  for (int16_t c : buffer_cells_)
    if (c != cur_.where[object]) out[static_cast<std::size_t>(first[static_cast<std::size_t>(others(c))]++)] = c;
  return first[kMaxObjects];
}

int GraspModelSearch::orderedMovers(uint32_t pickable, const Reaches& reach,
                                    std::array<int8_t, kMaxObjects>& out) const {
  // An object in nobody's way is seldom worth a buffer; the relaxation's choice, when it has
  // one, has the best chance of ending in its count.
  const uint32_t optimal = bound_.optimalBufferMoves(cur_);
  std::array<int, kMaxObjects> key{};
  int count = 0;
  for (uint32_t bits = pickable; bits; bits &= bits - 1) {
    const int k = __builtin_ctz(bits);
    const CellMask here = cur_.where[k] >= 0 ? CellMask().set(static_cast<std::size_t>(cur_.where[k]))
                                             : start_cells_[static_cast<std::size_t>(k)];
    int in_reach = 0;
    for (int j = 0; j < n_; ++j) in_reach += j != k && intersects(reach[static_cast<std::size_t>(j)], here);
    key[static_cast<std::size_t>(k)] = (optimal >> k & 1u ? 0 : kMaxObjects) - in_reach;
    int i = count++;  // insertion sort: stable, a handful of objects
    for (; i > 0 &&
           key[static_cast<std::size_t>(out[static_cast<std::size_t>(i - 1)])] > key[static_cast<std::size_t>(k)];
         --i)
      out[static_cast<std::size_t>(i)] = out[static_cast<std::size_t>(i - 1)];
    out[static_cast<std::size_t>(i)] = static_cast<int8_t>(k);
  }
  return count;
}

bool GraspModelSearch::settledInTheWay() {
  CellMask settled;
  for (int k = 0; k < n_; ++k)
    if (cur_.where[k] == goal_.where[k]) settled.set(static_cast<std::size_t>(goal_.where[k]));
  auto blocked = [&](const Place& p) {
    for (int g = p.first; g < p.first + p.count; ++g)
      if (!intersects(grasps_[static_cast<std::size_t>(g)].cells, settled)) return false;
    return true;
  };
  for (int k = 0; k < n_; ++k)
    if (cur_.where[k] != goal_.where[k] && (blocked(placeOf(k, cur_.where[k])) || blocked(placeOf(k, goal_.where[k]))))
      return true;
  return false;
}

bool GraspModelSearch::search(int g, int parked) {
  if (cur_ == goal_) return true;
  if (out_of_budget_) return false;
  const int h = bound_.remaining(cur_);
  if (h == BufferBound::kUnreachable || g + h > max_buffers_) return false;
  if (!visit(g) || settledInTheWay()) return false;
  if (++checks_ > max_checks_ || ((++expanded_ & 255) == 0 && deadline_->expired())) {
    out_of_budget_ = true;
    return false;
  }
  auto apply = [&](int object, int16_t to, int cost) {
    const int16_t from = cur_.where[object];
    const uint32_t bit = 1u << object;
    if (from >= 0) on_cells_.reset(static_cast<std::size_t>(from));
    on_cells_.set(static_cast<std::size_t>(to));
    const uint32_t saved_at_start = at_start_;
    at_start_ &= ~bit;
    cur_.where[object] = to;
    stack_.push_back({object, to});
    if (search(g + cost, cost ? object : -1)) return true;
    stack_.pop_back();
    cur_.where[object] = from;
    at_start_ = saved_at_start;
    on_cells_.reset(static_cast<std::size_t>(to));
    if (from >= 0) on_cells_.set(static_cast<std::size_t>(from));
    return false;
  };
  // The objects that can be picked where they stand (the same for every target), then straight
  // to the goal first: free of cost.
  uint32_t pickable = 0;
  for (int k = 0; k < n_; ++k)
    if (cur_.where[k] != goal_.where[k] && canPick(k)) pickable |= 1u << k;
  for (uint32_t bits = pickable; bits; bits &= bits - 1) {
    const int k = __builtin_ctz(bits);
    if (canPlace(k, goal_.where[k], othersCells(k)) && apply(k, goal_.where[k], 0)) return true;
  }
  if (g + 1 > max_buffers_) return false;
  if (parked >= 0) pickable &= ~(1u << parked);
  Reaches reach;
  reaches(reach);
  InTheWay in_way;
  countInTheWay(reach, in_way);
  std::array<int8_t, kMaxObjects> movers;
  std::array<int16_t, kMaxCells> cells;
  const int mover_count = orderedMovers(pickable, reach, movers);
  const int movers_tried = breadth_.movers > 0 ? std::min(breadth_.movers, mover_count) : mover_count;
  for (int m = 0; m < movers_tried; ++m) {
    const int k = movers[static_cast<std::size_t>(m)];
    const CellMask others = othersCells(k);
    const int count = orderedBufferCells(k, reach, in_way, cells);
    int placeable = 0;
    for (int i = 0; i < count && (breadth_.cells <= 0 || placeable < breadth_.cells); ++i) {
      const int16_t c = cells[static_cast<std::size_t>(i)];
      if (!canPlace(k, c, others)) continue;
      ++placeable;
      if (apply(k, c, 1)) return true;
    }
  }
  return false;
}

GraspModelSearch::Outcome GraspModelSearch::find(int max_buffers, long max_checks, const Deadline& deadline,
                                                 std::vector<Action>& plan, Breadth breadth) {
  const Arrangement start = cur_;
  max_buffers_ = max_buffers;
  breadth_ = breadth;
  max_checks_ = max_checks;
  deadline_ = &deadline;
  expanded_ = 0;
  checks_ = 0;
  out_of_budget_ = false;
  on_cells_.reset();
  at_start_ = 0;
  for (int k = 0; k < n_; ++k) {
    if (cur_.where[k] == Arrangement::kAtStart)
      at_start_ |= 1u << k;
    else
      on_cells_.set(static_cast<std::size_t>(cur_.where[k]));
  }
  // Moves learnt to fail only take moves away, so an arrangement that led to no plan with these
  // buffers still leads to none: the memo is kept from the last search with as many buffers,
  // unless that one ran out of budget. Not so in a narrow search, whose cells are the first
  // that pass the tests: a move learnt to fail lets another cell in.
  const bool narrow = breadth.movers > 0 || breadth.cells > 0;
  if (max_buffers != memo_buffers_ || !memo_complete_ || breadth.movers != memo_breadth_.movers ||
      breadth.cells != memo_breadth_.cells || (narrow && conflicts() != memo_conflicts_)) {
    memo_keys_.assign(1024, 0);
    memo_cost_.assign(1024, kUnexplored);
    memo_filled_ = 0;
    memo_buffers_ = max_buffers;
    memo_breadth_ = breadth;
  }
  memo_conflicts_ = conflicts();
  stack_.clear();
  const bool found = search(0, -1);
  plan = stack_;
  cur_ = start;
  memo_complete_ = !out_of_budget_;
  if (found) {
    // The arrangements on the plan did not fail: explored again by the next search.
    Arrangement a = start;
    for (std::size_t step = 0; step <= plan.size(); ++step) {
      const std::size_t i = memoSlot(memoKey(a));
      if (memo_keys_[i] != 0) memo_cost_[i] = kUnexplored;
      if (step < plan.size()) a.where[plan[step].object] = plan[step].to;
    }
    return Outcome::Found;
  }
  return out_of_budget_ ? Outcome::OutOfBudget : narrow ? Outcome::NotFound : Outcome::NoPlan;
}

}  // namespace shelf
