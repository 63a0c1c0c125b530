#include "shelf_rearrangement/task/perts.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

namespace shelf {
namespace {
// Share of the perturbations that follow the informed choice (of object, and of buffer cell);
// the rest draw from everything allowed, so that every perturbation stays reachable.
constexpr double kInformedShare = 0.8;
// After the first plan, this many draws in a row with nothing new to plan (every perturbation
// drawn explored or failed before) end the search: the nodes it may still perturb are used up.
constexpr int kMaxIdleDraws = 20000;
// The level of "no plan yet": above every plan's buffer count.
constexpr int kNoPlan = std::numeric_limits<int>::max();

// A local solve's counts into the search's.
void absorb(const SolveResult& r, PertsResult& res) {
  res.stats.moves_tried += r.moves_tried;
  res.stats.pruned_moves += r.pruned_moves;
  res.nodes_expanded += r.nodes_expanded;
  ++res.local_solves;
}
}  // namespace

Perts::Perts(const Scene& scene, const Instance& instance, MoveOracle& oracle, MonotoneSolver& local,
             const PlannerSettings& settings, unsigned seed)
    : scene_(scene),
      instance_(instance),
      oracle_(oracle),
      local_(local),
      settings_(settings),
      seed_(seed),
      rng_(seed) {}

void Perts::bufferCells(const Arrangement& a, const Arrangement& goal, int object, std::vector<int>& cells) const {
  CellMask blocked = occupiedCells(scene_, instance_, a, object);
  for (int k = 0; k < goal.count; ++k)
    if (goal.where[k] >= 0) blocked.set(static_cast<std::size_t>(goal.where[k]));
  const double min_dist = 2.0 * scene_.object_radius - 1e-9;  // touching is fine, overlap is not
  cells.clear();
  for (int c = 0; c < scene_.grid.size(); ++c) {
    if (blocked.test(static_cast<std::size_t>(c))) continue;
    const Eigen::Vector2d p = scene_.grid.center(c);
    bool clear = true;
    for (int k = 0; k < a.count && clear; ++k)
      if (k != object && (positionOf(scene_, instance_, a, k) - p).norm() < min_dist) clear = false;
    if (clear) cells.push_back(c);
  }
}

const std::vector<CellMask>& Perts::graspMasks(int object, int16_t where) {
  auto it = grasp_masks_.find({object, where});
  if (it == grasp_masks_.end())
    it = grasp_masks_.emplace(std::make_pair(object, where), oracle_.graspCells(object, where)).first;
  return it->second;
}

bool Perts::informedPerturbation(const Arrangement& cur, const Arrangement& goal, int& object, int& cell) {
  // Cells that grasps of the objects still to be moved pass through, counted per cell: where
  // they stand now and at their goals. An object standing on such cells is in the way; a
  // buffer on them would be in the way.
  std::vector<int>& interference = draw_.interference;
  std::vector<CellMask>& used = draw_.used;  // per object: cells some grasp of it needs
  interference.assign(static_cast<std::size_t>(scene_.grid.size()), 0);
  used.assign(static_cast<std::size_t>(cur.count), CellMask());
  for (int k = 0; k < cur.count; ++k) {
    if (cur.where[k] == goal.where[k]) continue;
    for (int16_t where : {cur.where[k], goal.where[k]})
      for (const CellMask& m : graspMasks(k, where)) used[k] |= m;
    for (int c = 0; c < scene_.grid.size(); ++c) interference[c] += used[k].test(c);
  }
  std::vector<int>& movable = draw_.movable;
  std::vector<double>& weight = draw_.weight;
  movable.clear();
  weight.clear();
  for (int k = 0; k < cur.count; ++k) {
    if (cur.where[k] == goal.where[k]) continue;
    const CellMask here = cur.where[k] >= 0 ? CellMask().set(cur.where[k])
                                            : scene_.grid.overlapping(instance_.objects[k].start, scene_.object_radius);
    int blocks = 0;
    for (int j = 0; j < cur.count; ++j) blocks += j != k && intersects(used[j], here);
    movable.push_back(k);
    weight.push_back(1.0 + 3.0 * blocks);
  }
  if (movable.empty()) return false;
  // Mostly an object whose buffer visit begins a relaxed plan with the fewest buffers (when the
  // relaxation names one); sometimes any, as the relaxation ignores what buffers are in the way of.
  const uint32_t optimal = bound_.optimalBufferMoves(cur);
  if (optimal && std::uniform_real_distribution<double>(0, 1)(rng_) < kInformedShare)
    for (std::size_t i = 0; i < movable.size(); ++i)
      if (!(optimal >> movable[i] & 1u)) weight[i] = 0.0;
  object = movable[std::discrete_distribution<std::size_t>(weight.begin(), weight.end())(rng_)];
  std::vector<int>& cells = draw_.cells;
  bufferCells(cur, goal, object, cells);
  if (cells.empty()) return false;
  // Mostly a cell no other remaining object's grasps need; sometimes any free cell, so that
  // every buffer stays reachable by the search.
  int least = 1 << 30;
  for (int c : cells) least = std::min(least, interference[c] - used[object].test(c));
  std::vector<int>& best = draw_.best;
  best.clear();
  for (int c : cells)
    if (interference[c] - used[object].test(c) == least) best.push_back(c);
  const std::vector<int>& pool = std::uniform_real_distribution<double>(0, 1)(rng_) < kInformedShare ? best : cells;
  cell = pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(rng_)];
  return true;
}

int Perts::selectNode(const Arrangement& goal, int max_key) {
  // Nodes grouped by key (std::map: deterministic order), updated incrementally with the nodes
  // added since the last call.
  for (; scanned_ < tree_.size(); ++scanned_) {
    const SearchNode& node = tree_.node(scanned_);
    if (node.arrangement == goal) continue;
    const int remaining = bound_.remaining(node.arrangement);
    if (remaining == BufferBound::kUnreachable) continue;  // no plan from here
    by_key_[node.level + (bound_keys_ ? std::max(1, remaining) : 1)].push_back(scanned_);
  }
  const auto end = by_key_.upper_bound(max_key);
  if (by_key_.begin() == end) return -1;
  const std::vector<int>* g = nullptr;
  int chosen = -1;
  for (auto it = by_key_.begin(); it != end && !g; ++it)
    if (attempts_[it->first] <
        static_cast<long>(settings_.perts_attempts_per_node) * static_cast<long>(it->second.size())) {
      g = &it->second;
      chosen = it->first;
    }
  if (!g) {
    const int lowest = by_key_.begin()->first;
    std::vector<double> weights;
    std::vector<std::pair<int, const std::vector<int>*>> groups;
    for (auto it = by_key_.begin(); it != end; ++it) {
      weights.push_back(std::pow(settings_.perts_level_decay, it->first - lowest));
      groups.push_back({it->first, &it->second});
    }
    std::discrete_distribution<int> pick_key(weights.begin(), weights.end());
    const auto& pick = groups[static_cast<std::size_t>(pick_key(rng_))];
    chosen = pick.first;
    g = pick.second;
  }
  ++attempts_[chosen];
  std::uniform_int_distribution<std::size_t> pick(0, g->size() - 1);
  return (*g)[pick(rng_)];
}

void Perts::reset() {
  tree_.clear();
  bound_keys_ = false;
  by_key_.clear();
  grasp_masks_.clear();
  attempts_.clear();
  failed_.clear();
  scanned_ = 0;
  rng_.seed(seed_);
}

int Perts::bestLevel(const Incumbent& best) const {
  return best.goal_node >= 0 ? std::min(tree_.node(best.goal_node).level, best.model_level) : best.model_level;
}

void Perts::reportStage(PlanStage stage, const PertsResult& res) {
  if (!progress_) return;
  progress_->movesTried(res.stats.moves_tried);
  progress_->stage(stage);
}

void Perts::reportBest(const Incumbent& best) {
  if (progress_ && bestLevel(best) < kNoPlan) progress_->bestBuffers(bestLevel(best));
}

PertsResult Perts::solve(const Arrangement& start, const Arrangement& goal, const JointVector& q_start,
                         const Deadline& deadline) {
  PertsResult res;
  reset();
  bound_.build(oracle_, start, goal, deadline);
  if (bound_.available()) {
    res.stats.relaxation_buffer_bound = res.stats.buffer_lower_bound = bound_.remaining(start);
    res.stats.relaxation_bound_exact = bound_.exact() ? 1 : 0;
  }
  const int root = tree_.addRoot(start, q_start, 0);
  const SolveResult r = local_.solve(tree_, root, goal, deadline);
  absorb(r, res);
  Incumbent best;
  best.goal_node = r.solved ? r.goal_node : -1;
  reportBest(best);
  // A complete monotone search that ended without a plan proves, for this motion layer, that
  // one buffer is needed.
  if (!r.solved && !r.timed_out && res.stats.buffer_lower_bound == 0) res.stats.buffer_lower_bound = 1;
  // Not monotone on the roadmap: first the candidates of the grasp model, planned for real
  // (planWithModel), from the relaxation's own count: the thorough moves may reach a grasp by a
  // way the roadmap lacks, so a plan without buffers is still asked for where the grasps allow one.
  const bool use_model = best.goal_node < 0 && settings_.perts_model_move_budget > 0 && bound_.available();
  if (use_model) reportStage(PlanStage::GraspModel, res);
  if (use_model && planWithModel(start, goal, q_start, std::max(0, res.stats.relaxation_buffer_bound),
                                 settings_.perts_model_move_budget, deadline, best.model_plan, res.stats))
    best.model_level = res.stats.model_plan_buffers;
  reportBest(best);
  if (bestLevel(best) == kNoPlan) reportStage(PlanStage::Perturbations, res);
  perturbUntilDone(goal, deadline, best, res);
  finish(start, goal, q_start, deadline, best, res);
  return res;
}

void Perts::perturbUntilDone(const Arrangement& goal, const Deadline& deadline, Incumbent& best, PertsResult& res) {
  // Until a plan is found, the deadline alone bounds the search. Then, for a multiple of the
  // moves planned to find it (moves, not seconds, so that a seed gives one plan however busy the
  // machine), the search goes on among the nodes through which the bound allows a plan with
  // fewer buffers (a plan's level is its buffer count); none left, or none with a perturbation
  // not tried yet, it stops.
  long move_budget = -1;  // moves the whole search may plan (-1: until the first plan)
  int idle_draws = 0;     // since the last move planned
  while (!deadline.expired() && (move_budget < 0 || res.stats.moves_tried < move_budget)) {
    if (bestLevel(best) < kNoPlan && move_budget < 0) {
      res.stats.first_plan_buffers = bestLevel(best);
      move_budget = res.stats.moves_tried +
                    static_cast<long>(settings_.perts_improve_effort * static_cast<double>(res.stats.moves_tried));
      reportStage(PlanStage::Improving, res);
      tree_.allowRevisitsAtLowerLevels(true);
      bound_keys_ = true;  // every node sorted again, by the bound
      by_key_.clear();
      attempts_.clear();
      scanned_ = 0;
      continue;
    }
    if (settings_.perts_max_perturbations > 0 && res.perturbations >= settings_.perts_max_perturbations) break;
    const int max_key = move_budget >= 0 ? bestLevel(best) - 1 : kNoPlan;
    const int sel = selectNode(goal, max_key);
    if (sel < 0 || (move_budget >= 0 && ++idle_draws > kMaxIdleDraws)) break;
    if (perturbAndGrow(sel, goal, deadline, best, res)) idle_draws = 0;
  }
}

bool Perts::perturbAndGrow(int sel, const Arrangement& goal, const Deadline& deadline, Incumbent& best,
                           PertsResult& res) {
  const Arrangement cur = tree_.node(sel).arrangement;
  // PerturbNode: an object not at its goal to a free buffer cell, both drawn at random but
  // informed by the grasps (see informedPerturbation).
  int obj = -1, cell = -1;
  if (!informedPerturbation(cur, goal, obj, cell)) return false;
  Arrangement pert = cur;
  pert.where[obj] = static_cast<int16_t>(cell);
  const int level = tree_.node(sel).level + 1;
  if (tree_.explored(pert, level)) return false;  // explored already
  const uint64_t key =
      (static_cast<uint64_t>(cur.hash()) * 31u + static_cast<uint64_t>(obj)) * 1021u + static_cast<uint64_t>(cell);
  if (failed_.count(key)) return false;
  Motion m;
  ++res.perturbation_attempts;
  ++res.stats.moves_tried;
  if (progress_) progress_->movesTried(res.stats.moves_tried);
  const JointVector q = tree_.node(sel).q;
  if (!oracle_.move(cur, obj, static_cast<int16_t>(cell), q, deadline, m)) {
    if (!deadline.expired()) failed_.insert(key);
    return true;
  }
  m.object = obj;
  m.from = cur.where[obj];
  m.to = static_cast<int16_t>(cell);
  const int pnode = tree_.add(sel, pert, std::move(m), level);
  ++res.perturbations;
  const SolveResult r = local_.solve(tree_, pnode, goal, deadline);
  absorb(r, res);
  if (r.solved && (best.goal_node < 0 || tree_.node(r.goal_node).level < tree_.node(best.goal_node).level))
    best.goal_node = r.goal_node;
  reportBest(best);
  return true;
}

void Perts::finish(const Arrangement& start, const Arrangement& goal, const JointVector& q_start,
                   const Deadline& deadline, Incumbent& best, PertsResult& res) {
  res.nodes = tree_.size();
  const int level = bestLevel(best);
  if (level == kNoPlan) {
    res.status = res.stats.buffer_lower_bound == BufferBound::kUnreachable ? PlanStatus::BlockedInEveryOrder
                 : deadline.expired()                                      ? PlanStatus::TimeLimit
                                                                           : PlanStatus::SearchExhausted;
    return;
  }
  res.status = PlanStatus::Solved;
  // Found when the deadline came before the search loop saw it.
  if (res.stats.first_plan_buffers < 0) res.stats.first_plan_buffers = level;
  res.solution = best.goal_node >= 0 && tree_.node(best.goal_node).level < best.model_level
                     ? tree_.traceBack(best.goal_node)
                     : std::move(best.model_plan);
  if (settings_.perts_drop_buffers) reportStage(PlanStage::Improving, res);
  if (settings_.perts_drop_buffers)
    res.stats.buffers_dropped = dropBuffers(res.solution, start, goal, q_start, deadline, res.stats.moves_tried);
  int to_move = 0;
  for (int k = 0; k < start.count; ++k)
    if (start.where[k] != goal.where[k]) ++to_move;
  res.stats.buffers = static_cast<int>(res.solution.motions.size()) - to_move;
  if (!bound_.available()) return;
  const auto proof_start = std::chrono::steady_clock::now();
  res.stats.proven_buffer_bound = provenBufferBound(start, goal, res.stats.buffers, deadline);
  res.stats.proof_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - proof_start).count();
}

int Perts::provenBufferBound(const Arrangement& start, const Arrangement& goal, int buffers, const Deadline& deadline) {
  int proven = std::max(0, bound_.remaining(start));
  if (proven >= buffers || settings_.perts_prove_checks <= 0) return proven;
  GraspModelSearch model(scene_, instance_, oracle_, start, goal, bound_);
  std::vector<Action> plan;
  long checks_left = settings_.perts_prove_checks;
  while (proven < buffers && checks_left > 0 &&
         model.find(proven, checks_left, deadline, plan) == GraspModelSearch::Outcome::NoPlan) {
    checks_left -= model.checksMade();
    ++proven;
  }
  return proven;
}

bool Perts::replan(const std::vector<Action>& actions, Solution& s, const Arrangement& start,
                   const JointVector& q_start, const Deadline& deadline, long& moves_tried) {
  Arrangement a = start;
  JointVector q = q_start;
  for (const Motion& m : s.motions) {
    a.where[m.object] = m.to;
    if (!m.segments.empty()) q = m.end();
  }
  for (std::size_t i = s.motions.size(); i < actions.size(); ++i) {
    const auto [object, to] = actions[i];
    if (a.where[object] == to) continue;
    Motion m;
    ++moves_tried;
    if (!oracle_.move(a, object, to, q, deadline, m)) return false;
    m.object = object;
    m.from = a.where[object];
    m.to = to;
    a.where[object] = to;
    if (!m.segments.empty()) q = m.end();
    s.motions.push_back(std::move(m));
  }
  return true;
}

int Perts::dropBuffers(Solution& s, const Arrangement& start, const Arrangement& goal, const JointVector& q_start,
                       const Deadline& deadline, long& moves_tried) {
  int dropped = 0;
  for (bool improved = true; improved && !deadline.expired();) {
    improved = false;
    for (std::size_t i = 0; i < s.motions.size() && !improved && !deadline.expired(); ++i) {
      const int object = s.motions[i].object;
      if (s.motions[i].to == goal.where[object]) continue;  // not a buffer visit
      for (const bool straight : {false, true}) {
        std::vector<Action> actions;
        for (std::size_t j = 0; j < s.motions.size(); ++j) {
          const Motion& m = s.motions[j];
          if (j == i) {
            if (straight) actions.push_back({object, goal.where[object]});
          } else if (!(straight && j > i && m.object == object)) {
            actions.push_back({m.object, m.to});
          }
        }
        Solution trial;
        trial.motions.assign(s.motions.begin(), s.motions.begin() + static_cast<std::ptrdiff_t>(i));
        if (replan(actions, trial, start, q_start, deadline, moves_tried)) {
          dropped += static_cast<int>(s.motions.size() - trial.motions.size());
          s = std::move(trial);
          improved = true;
          break;
        }
      }
    }
  }
  return dropped;
}

bool Perts::planWithModel(const Arrangement& start, const Arrangement& goal, const JointVector& q_start,
                          int min_buffers, long max_moves, const Deadline& deadline, Solution& plan,
                          PlanStatistics& stats) {
  GraspModelSearch model(scene_, instance_, oracle_, start, goal, bound_);
  const long end = stats.moves_tried + max_moves;
  const int to_move = start.count - __builtin_popcount(atGoalMask(start, goal));
  // Checks the model may make per complete search, and in all (about 0.1 us a check: two seconds
  // and twenty): a model too large to search through hands over to the perturbations soon.
  constexpr long kCandidateChecks = 20000000;
  long checks_left = 10 * kCandidateChecks;
  std::vector<Action> actions;
  Solution trial;  // the motions of the last candidate, up to the move that failed
  bool found = false;
  // What is proven before the model: the relaxation's count (the roadmap's raised bound holds for
  // the roadmap's moves, not for the model's thorough ones). The model raises it by one for each
  // count it searched through without a plan.
  stats.model_buffer_bound = std::max(0, min_buffers);
  // Once a complete search has run out of budget, each count is searched narrowly, in these
  // breadths one after the other, each with a budget of its own: which one finds a plan the
  // motion layer carries out soonest differs from instance to instance.
  constexpr GraspModelSearch::Breadth kNarrow[] = {{2, 2}, {3, 2}, {1, 2}};
  constexpr long kNarrowChecks = 4000000;
  int narrow = -1;  // the breadth in kNarrow searched with (-1: complete searches)
  for (int buffers = min_buffers;
       !found && buffers <= to_move && checks_left > 0 && stats.moves_tried < end && !deadline.expired();) {
    const GraspModelSearch::Outcome outcome =
        narrow < 0 ? model.find(buffers, std::min(kCandidateChecks, checks_left), deadline, actions)
                   : model.find(buffers, std::min(kNarrowChecks, checks_left), deadline, actions,
                                kNarrow[static_cast<std::size_t>(narrow)]);
    checks_left -= model.checksMade();
    if (outcome != GraspModelSearch::Outcome::Found) {
      // None with this many buffers: a bound as long as no search before ran out of budget.
      if (outcome == GraspModelSearch::Outcome::NoPlan && stats.model_buffer_bound == buffers)
        ++stats.model_buffer_bound;
      if (outcome != GraspModelSearch::Outcome::NoPlan && narrow + 1 < static_cast<int>(std::size(kNarrow))) {
        ++narrow;  // the next breadth, at the same count
        continue;
      }
      ++buffers;  // none left with this many: one more
      if (narrow >= 0) narrow = 0;
      continue;
    }
    // The moves the last candidate shares with this one are planned already.
    std::size_t same = 0;
    while (same < trial.motions.size() && same < actions.size() && trial.motions[same].object == actions[same].object &&
           trial.motions[same].to == actions[same].to)
      ++same;
    trial.motions.resize(same);
    // A candidate's move that fails is learnt and shapes every later candidate: worth a
    // thorough try (the reduction learnFailure makes is not: it looks for the objects in the way).
    oracle_.setThorough(true);
    const bool planned = replan(actions, trial, start, q_start, deadline, stats.moves_tried);
    oracle_.setThorough(false);
    if (planned) {
      found = true;
      break;
    }
    if (deadline.expired()) break;
    // The candidate's first move that failed, learnt from the arrangement before it.
    Arrangement a = start;
    JointVector q = q_start;
    for (const Motion& m : trial.motions) {
      a.where[m.object] = m.to;
      if (!m.segments.empty()) q = m.end();
    }
    const Action& failed = actions[trial.motions.size()];
    model.learnFailure(a, failed.object, failed.to, q, deadline, stats.moves_tried);
  }
  stats.model_conflicts = model.conflicts();
  if (!found) return false;
  stats.model_plan_buffers = static_cast<int>(trial.motions.size()) - to_move;
  plan = std::move(trial);
  return true;
}

}  // namespace shelf
