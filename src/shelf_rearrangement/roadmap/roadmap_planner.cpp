#include "shelf_rearrangement/roadmap/roadmap_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace shelf {
namespace {
constexpr int kMaxConnections = 4;          // roadmap nodes kept per joined configuration
constexpr double kDirectTryDistance = 0.6;  // rad: try the straight motion first when this close
constexpr int kDeadlinePollMask = 255;
constexpr double kSamePlace = 1e-9;  // m: an object this close to a cell centre stands on the cell
}  // namespace

SceneObjects objectsOf(const Scene& scene, const Instance& instance, const Arrangement& a, int except,
                       std::array<Eigen::Vector2d, kMaxObjects>& xy) {
  SceneObjects objects{xy.data(), positionsExcept(scene, instance, a, except, xy), CellMask()};
  for (int k = 0; k < a.count; ++k) {
    if (k == except || a.where[k] == Arrangement::kAbsent) continue;
    if (a.where[k] == Arrangement::kAtStart)
      objects.off_grid |= 1u << k;
    else
      objects.occupied.set(static_cast<std::size_t>(a.where[k]));
  }
  return objects;
}

RoadmapPlanner::RoadmapPlanner(const LabeledRoadmap& roadmap, CollisionWorld& world, const RoadmapQuerySettings& query,
                               const CollisionSettings& collision, const HeldObject& held,
                               std::shared_ptr<StaticEdgeVerdicts> statics)
    : roadmap_(roadmap),
      world_(world),
      query_(query),
      checker_(world, collision, held),
      statics_(statics ? std::move(statics) : std::make_shared<StaticEdgeVerdicts>(roadmap.edgeCount())) {
  if (roadmap_.half_transit.size() != roadmap_.targets.size() ||
      roadmap_.half_transfer.size() != roadmap_.targets.size())
    throw std::invalid_argument("RoadmapPlanner: the roadmap's half-edge labels are not set (indexHalfEdges)");
  const int n = roadmap_.nodeCount();
  nn_.setDistanceFunction([this](const int& a, const int& b) {
    const auto qa = a < 0 ? Eigen::Map<const Eigen::VectorXd>(probe_.data(), probe_.size()) : roadmap_.node(a);
    const auto qb = b < 0 ? Eigen::Map<const Eigen::VectorXd>(probe_.data(), probe_.size()) : roadmap_.node(b);
    return (qa - qb).norm();
  });
  std::vector<int> all(n);
  for (int v = 0; v < n; ++v) all[v] = v;
  nn_.add(all);
  g_.assign(n + 1, 0.0);
  sink_cost_.assign(n + 1, 0.0);
  parent_.assign(n + 1, -1);
  parent_edge_.assign(n + 1, -1);
  seen_.assign(n + 1, 0);
  closed_.assign(n + 1, 0);
  sink_of_.assign(n + 1, 0);
  flooded_.assign(n, 0);
  flood_queue_.reserve(n);
  edge_state_.assign(roadmap_.edgeCount(), EdgeState());
  for (int e = 0; e < roadmap_.edgeCount(); ++e) noteStaticVerdicts(e);
  heap_.reserve(4 * static_cast<std::size_t>(roadmap_.targets.size()) + 16);
}

void RoadmapPlanner::setOffGridObjects(const std::vector<Eigen::Vector2d>& positions) {
  const CellGrid& grid = world_.scene().grid;
  off_grid_xy_ = positions;
  off_grid_cell_.clear();
  for (const Eigen::Vector2d& p : positions) {
    int nearest = 0;
    for (int c = 1; c < grid.size(); ++c)
      if ((grid.center(c) - p).squaredNorm() < (grid.center(nearest) - p).squaredNorm()) nearest = c;
    off_grid_cell_.push_back(nearest);
  }
  for (EdgeState& st : edge_state_) st.swept = st.touched[0] = st.touched[1] = 0;
  joins_.clear();  // their verdicts name the off-grid objects
  join_index_.clear();
}

bool RoadmapPlanner::offGridClear(int e, MotionMode mode, int k) {
  EdgeState& st = edge_state_[static_cast<std::size_t>(e)];
  const int m = mode == MotionMode::Transfer;
  if (!(st.swept >> m & 1)) {
    // The verdicts of every off-grid object at once: one pass along the edge, the arm posed once
    // per step, costs little more than the check of one object.
    const auto [a, b] = roadmap_.edges[e];
    const JointVector qa = roadmap_.nodeConfig(a), qb = roadmap_.nodeConfig(b);
    const int objects = static_cast<int>(off_grid_xy_.size());
    uint32_t touched = 0;
    const uint32_t all = objects >= 32 ? ~0u : (1u << objects) - 1;
    const int n = checker_.segments(qa, qb);
    for (int i = 0; i <= n && touched != all; ++i) {
      checker_.poseAt(qa, qb, i, n, mode == MotionMode::Transfer);
      addTouchedOffGrid(touched);
    }
    st.swept |= 1 << m;
    st.touched[m] = touched;
  }
  return !(st.touched[m] >> k & 1u);
}

void RoadmapPlanner::addTouchedOffGrid(uint32_t& touched) const {
  for (std::size_t j = 0; j < off_grid_xy_.size(); ++j)
    if (!(touched >> j & 1u) && !world_.clearOfObjects(&off_grid_xy_[j], 1, checker_.settings().safety_margin))
      touched |= 1u << j;
}

RoadmapPlanner::JoinSet& RoadmapPlanner::joinSet(const JointVector& q) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes of the joint values
  const auto* bytes = reinterpret_cast<const unsigned char*>(q.data());
  for (std::size_t i = 0; i < sizeof(double) * static_cast<std::size_t>(q.size()); ++i)
    h = (h ^ bytes[i]) * 1099511628211ull;
  const auto it = join_index_.try_emplace(h, -1).first;
  for (int i = it->second; i >= 0; i = joins_[static_cast<std::size_t>(i)].next)
    if (joins_[static_cast<std::size_t>(i)].q == q) return joins_[static_cast<std::size_t>(i)];
  JoinSet js;
  js.q = q;
  js.next = it->second;
  probe_ = q;
  nn_.nearestK(-1, query_.connect_neighbours, near_);
  for (int u : near_) js.near.push_back({u, (roadmap_.nodeConfig(u) - q).norm()});
  for (auto& v : js.verdicts) v.resize(js.near.size());
  it->second = static_cast<int>(joins_.size());
  joins_.push_back(std::move(js));
  return joins_.back();
}

bool RoadmapPlanner::joinClear(JoinSet& js, std::size_t i, bool holding) {
  JoinVerdict& v = js.verdicts[holding][i];
  const JointVector qu = roadmap_.nodeConfig(js.near[i].first);
  if (v.state == 2) return false;
  const CellMask ask = on_cells_ & ~v.known;
  if (v.state == 0 || ask.any()) {
    // One pass along the straight motion: on the first, shelf and arm and every off-grid
    // object; on each, the cells asked about for the first time -- what the exact check
    // against these objects would find. (q itself is checked by every query that joins it.)
    const CollisionSettings& s = checker_.settings();
    const bool first = v.state == 0;
    CellMask open = ask;  // asked cells not found touched yet
    const int n = checker_.segments(js.q, qu);
    const bool clear = coarseToFine(n, false, [&](int k) {
      checker_.poseAt(js.q, qu, k, n, holding);
      if (first &&
          (!world_.robotValid(s.safety_margin) || (holding && !world_.heldValid(s.safety_margin, s.max_held_tilt))))
        return false;
      if (first) addTouchedOffGrid(v.off_grid);
      for (std::size_t c = open._Find_first(); c < open.size(); c = open._Find_next(c)) {
        const Eigen::Vector2d centre = world_.scene().grid.center(static_cast<int>(c));
        if (!world_.clearOfObjects(&centre, 1, s.safety_margin)) {
          v.touched.set(c);
          open.reset(c);
        }
      }
      return true;
    });
    if (!clear) {
      v.state = 2;
      return false;
    }
    v.state = 1;
    v.known |= ask;
  }
  if (intersects(v.touched, on_cells_) || (v.off_grid & present_off_grid_)) return false;
  return unvouched_.empty() || checker_.segmentValid(js.q, qu, unvouchedObjects(), holding, Statics::None, true);
}

bool RoadmapPlanner::connect(const JointVector& q, bool holding, bool widen, std::vector<std::pair<int, double>>& out) {
  out.clear();
  JoinSet& js = joinSet(q);
  bool is_node = false;
  int joined = 0;
  for (std::size_t i = 0; i < js.near.size(); ++i) {
    const auto [u, d] = js.near[i];
    if (d < 1e-9) {  // q is this node (the nearest, so the first)
      out.emplace_back(u, 0.0);
      is_node = true;
      if (!widen) return true;
      continue;
    }
    if (joined < kMaxConnections && joinClear(js, i, holding)) {
      out.emplace_back(u, d);
      ++joined;
    }
  }
  return is_node;
}

bool RoadmapPlanner::fineValid(int e, bool holding) {
  std::vector<uint8_t>& verdict = holding ? statics_->held : statics_->robot;
  if (verdict[e] == 0) {
    const auto [a, b] = roadmap_.edges[e];
    const SceneObjects none;
    bool ok = holding ? roadmap_.holdable[e] && fineValid(e, false) : true;
    ok = ok && checker_.segmentValid(roadmap_.nodeConfig(a), roadmap_.nodeConfig(b), none, holding,
                                     holding ? Statics::HeldOnly : Statics::All);
    verdict[e] = ok ? 1 : 2;
    noteStaticVerdicts(e);
  }
  return verdict[e] == 1;
}

void RoadmapPlanner::noteStaticVerdicts(int e) {
  EdgeState& st = edge_state_[static_cast<std::size_t>(e)];
  if (statics_->robot[e] == 2) st.blocked = 3;
  if (statics_->held[e] == 2 || !roadmap_.holdable[e]) st.blocked |= 2;
}

void RoadmapPlanner::sortObjects(const SceneObjects& objects) {
  // An object standing on a cell of `occupied` needs no check of a labelled edge: the labels
  // cover the whole sweep (see LabeledRoadmap), so a path A* took clear of the cell keeps clear
  // of it. An off-grid object the query names has its kept verdicts. The rest -- say an
  // off-grid object given only by the cells it overlaps -- are checked exactly.
  unvouched_.clear();
  on_cells_.reset();
  present_off_grid_ = 0;
  blocked_cells_ = objects.occupied;
  for (uint32_t bits = objects.off_grid; bits; bits &= bits - 1)
    blocked_cells_.set(static_cast<std::size_t>(off_grid_cell_[__builtin_ctz(bits)]));
  const CellGrid& grid = world_.scene().grid;
  for (int i = 0; i < objects.count; ++i) {
    const Eigen::Vector2d& p = objects.xy[i];
    const int cell = grid.cellAt(p, kSamePlace);
    if (cell >= 0 && objects.occupied.test(static_cast<std::size_t>(cell))) {
      on_cells_.set(static_cast<std::size_t>(cell));
      continue;
    }
    bool vouched = false;
    for (uint32_t bits = objects.off_grid; bits && !vouched; bits &= bits - 1)
      if ((off_grid_xy_[__builtin_ctz(bits)] - p).norm() < kSamePlace) {
        present_off_grid_ |= bits & -bits;
        vouched = true;
      }
    if (!vouched) unvouched_.push_back(p);
  }
}

bool RoadmapPlanner::edgeExactlyValid(int e, const SceneObjects& objects, MotionMode mode) {
  EdgeState& st = edge_state_[static_cast<std::size_t>(e)];
  if (st.checked == query_id_) return st.ok;
  const auto [a, b] = roadmap_.edges[e];
  const bool holding = mode == MotionMode::Transfer;
  bool ok = fineValid(e, holding);
  if (labeled_) {
    const CellMask& label = holding ? roadmap_.transfer[e] : roadmap_.transit[e];
    ok = ok && !intersects(label, objects.occupied);
    for (uint32_t bits = objects.off_grid; bits && ok; bits &= bits - 1)
      ok = offGridClear(e, mode, __builtin_ctz(bits));
    ok = ok && (unvouched_.empty() || checker_.segmentValid(roadmap_.nodeConfig(a), roadmap_.nodeConfig(b),
                                                            unvouchedObjects(), holding, Statics::None));
  } else {
    ok = ok && checker_.segmentValid(roadmap_.nodeConfig(a), roadmap_.nodeConfig(b), objects, holding, Statics::None);
  }
  st.checked = query_id_;
  st.ok = ok;
  return ok;
}

bool RoadmapPlanner::edgeUsable(int h, const SceneObjects& objects, MotionMode mode) {
  const int e = roadmap_.edge_of[h];
  if (!labeled_) return edgeExactlyValid(e, objects, mode);
  // The label first: it is read in CSR order; the edge's state is one record elsewhere.
  const CellMask& label = mode == MotionMode::Transit ? roadmap_.half_transit[h] : roadmap_.half_transfer[h];
  if (intersects(label, blocked_cells_)) return false;
  const EdgeState& st = edge_state_[static_cast<std::size_t>(e)];
  return !staticallyInvalid(e, mode) && !(st.checked == query_id_ && !st.ok) &&
         !(st.touched[mode == MotionMode::Transfer] & objects.off_grid);
}

bool RoadmapPlanner::anyEdgeUsable(int v, const SceneObjects& objects, MotionMode mode) {
  for (int h = roadmap_.offsets[v]; h < roadmap_.offsets[v + 1]; ++h)
    if (edgeUsable(h, objects, mode)) return true;
  return false;
}

bool RoadmapPlanner::seedSearch(const std::vector<std::pair<int, double>>& sources,
                                const std::vector<std::pair<int, double>>& sinks, const JointVector& goal) {
  heap_.clear();
  for (const auto& [v, cost] : sinks) {
    sink_of_[v] = search_id_;
    sink_cost_[v] = cost;
  }
  for (const auto& [v, cost] : sources) {
    if (seen_[v] == search_id_ && g_[v] <= cost) continue;
    seen_[v] = search_id_;
    g_[v] = cost;
    parent_[v] = -1;
    parent_edge_[v] = -1;
    heap_.emplace_back(cost + heuristic(v, goal), v);
    std::push_heap(heap_.begin(), heap_.end(), HeapOrder());
  }
  flood_queue_.clear();
  bool flooding = true;
  for (const auto& [v, cost] : sinks) {
    if (flooded_[v] == search_id_) continue;
    flooded_[v] = search_id_;
    flood_queue_.push_back(v);
    flooding = flooding && seen_[v] != search_id_;  // a source is a sink: nothing to prove
  }
  return flooding;
}

bool RoadmapPlanner::floodStep(std::size_t& next, const SceneObjects& objects, MotionMode mode, bool& flooding) {
  if (next == flood_queue_.size()) return false;  // the sinks' side is closed, with no source in it
  const int w = flood_queue_[next++];
  ++counters_.search_steps;
  for (int h = roadmap_.offsets[w]; h < roadmap_.offsets[w + 1] && flooding; ++h) {
    const int u = roadmap_.targets[h];
    if (flooded_[u] == search_id_ || !edgeUsable(h, objects, mode)) continue;
    flooded_[u] = search_id_;
    flood_queue_.push_back(u);
    flooding = seen_[u] != search_id_;  // met A*: the sides may join, A* alone decides
  }
  return true;
}

void RoadmapPlanner::tracePath(std::vector<int>& nodes, std::vector<int>& edges) const {
  nodes.clear();
  edges.clear();
  for (int u = parent_[roadmap_.nodeCount()]; u >= 0; u = parent_[u]) {
    nodes.push_back(u);
    edges.push_back(parent_edge_[u]);
  }
  std::reverse(nodes.begin(), nodes.end());
  std::reverse(edges.begin(), edges.end());  // edges[i] joins nodes[i-1] and nodes[i]; edges[0] = -1
}

bool RoadmapPlanner::astar(const std::vector<std::pair<int, double>>& sources,
                           const std::vector<std::pair<int, double>>& sinks, const JointVector& goal,
                           const SceneObjects& objects, MotionMode mode, const Deadline& deadline,
                           std::vector<int>& nodes, std::vector<int>& edges) {
  ++counters_.searches;
  ++search_id_;
  const int n = roadmap_.nodeCount();  // index n is the goal configuration itself
  bool flooding = seedSearch(sources, sinks, goal);
  std::size_t flood_next = 0;
  long pops = 0;
  while (!heap_.empty()) {
    if ((++pops & kDeadlinePollMask) == 0 && deadline.expired()) return false;
    if (flooding && !floodStep(flood_next, objects, mode, flooding)) return false;
    std::pop_heap(heap_.begin(), heap_.end(), HeapOrder());
    const int v = heap_.back().second;
    heap_.pop_back();
    if (closed_[v] == search_id_) continue;
    closed_[v] = search_id_;
    ++counters_.search_steps;
    if (v == n) {
      tracePath(nodes, edges);
      return true;
    }
    auto relax = [&](int u, double ng, int edge) {
      if (closed_[u] == search_id_ || (seen_[u] == search_id_ && g_[u] <= ng)) return;
      seen_[u] = search_id_;
      g_[u] = ng;
      parent_[u] = v;
      parent_edge_[u] = edge;
      heap_.emplace_back(ng + heuristic(u, goal), u);
      std::push_heap(heap_.begin(), heap_.end(), HeapOrder());
    };
    if (sink_of_[v] == search_id_) relax(n, g_[v] + sink_cost_[v], -1);
    for (int h = roadmap_.offsets[v]; h < roadmap_.offsets[v + 1]; ++h) {
      const int u = roadmap_.targets[h];
      if (closed_[u] == search_id_ || !edgeUsable(h, objects, mode)) continue;
      const int e = roadmap_.edge_of[h];
      relax(u, g_[v] + roadmap_.edge_length[e], e);
    }
  }
  return false;
}

bool RoadmapPlanner::query(const JointVector& from, const JointVector& to, const SceneObjects& objects, MotionMode mode,
                           const Deadline& deadline, std::vector<JointVector>& path) {
  ++counters_.queries;
  ++query_id_;
  const bool holding = mode == MotionMode::Transfer;
  path.clear();
  // An end in collision has no path: say so before trying to join it to the roadmap. Both ends
  // are checked from here on, so the straight motions from them skip their first configuration.
  if (!checker_.configurationValid(from, objects, holding, Statics::All) ||
      !checker_.configurationValid(to, objects, holding, Statics::All))
    return false;
  sortObjects(objects);
  if ((to - from).cwiseAbs().maxCoeff() < kDirectTryDistance &&
      checker_.segmentValid(from, to, objects, holding, Statics::All, true)) {
    path = {from, to};
    return true;
  }
  const bool from_node = connect(from, holding, false, sources_);
  const bool to_node = connect(to, holding, false, sinks_);
  if (!sources_.empty() && !sinks_.empty() && searchLazily(from, to, objects, mode, deadline, path)) return true;
  // A node whose own edges are all blocked -- say the pre-grasp the robot stands at, right in
  // front of the object it has just placed -- may still leave by a straight motion to a node
  // nearby. Only such a node: widening any node would double the cost of every failing query.
  const bool widen_from = from_node && !anyEdgeUsable(sources_.front().first, objects, mode);
  const bool widen_to = to_node && !anyEdgeUsable(sinks_.front().first, objects, mode);
  if (!(widen_from || widen_to) || deadline.expired()) return false;
  if (widen_from) connect(from, holding, true, sources_);
  if (widen_to) connect(to, holding, true, sinks_);
  return !sources_.empty() && !sinks_.empty() && searchLazily(from, to, objects, mode, deadline, path);
}

bool RoadmapPlanner::searchLazily(const JointVector& from, const JointVector& to, const SceneObjects& objects,
                                  MotionMode mode, const Deadline& deadline, std::vector<JointVector>& path) {
  const int repairs = query_.max_lazy_repairs;
  for (int attempt = 0; attempt <= repairs; ++attempt) {
    if (deadline.expired()) return false;
    const auto t0 = std::chrono::steady_clock::now();
    const bool found = astar(sources_, sinks_, to, objects, mode, deadline, path_nodes_, path_edges_);
    counters_.search_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!found) return false;
    bool clean = true;
    if (labeled_)
      for (int e : path_edges_) {
        if (e < 0 || edgeExactlyValid(e, objects, mode)) continue;
        clean = false;
        ++counters_.lazy_repairs;
        // Which off-grid objects the edge touches, kept for later queries (unless it failed
        // against the shelf, which says nothing about them).
        if (!staticallyInvalid(e, mode))
          for (uint32_t bits = objects.off_grid; bits; bits &= bits - 1) offGridClear(e, mode, __builtin_ctz(bits));
      }
    if (!clean) continue;
    path.push_back(from);
    for (int v : path_nodes_) {
      const JointVector q = roadmap_.nodeConfig(v);
      if ((q - path.back()).norm() > 1e-12) path.push_back(q);
    }
    if ((to - path.back()).norm() > 1e-12) path.push_back(to);
    return true;
  }
  return false;
}

void RoadmapPlanner::shortcut(std::vector<JointVector>& path, const SceneObjects& objects, bool holding, int iterations,
                              std::mt19937_64& rng) {
  for (int it = 0; it < iterations && path.size() > 2; ++it) {
    const int n = static_cast<int>(path.size());
    int i = static_cast<int>(rng() % n), j = static_cast<int>(rng() % n);
    if (i > j) std::swap(i, j);
    if (j - i < 2) continue;
    if (checker_.segmentValid(path[i], path[j], objects, holding, Statics::All))
      path.erase(path.begin() + i + 1, path.begin() + j);
  }
}

}  // namespace shelf
