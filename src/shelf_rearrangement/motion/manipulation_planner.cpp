#include "shelf_rearrangement/motion/manipulation_planner.h"

#include <algorithm>
#include <numeric>

namespace shelf {
namespace {

TrajectorySegment segment(TrajectorySegment::Kind kind, bool holding, std::vector<JointVector> waypoints) {
  TrajectorySegment s;
  s.kind = kind;
  s.holding = holding;
  s.waypoints = std::move(waypoints);
  return s;
}

}  // namespace

ManipulationPlanner::ManipulationPlanner(const LabeledRoadmap& roadmap, CollisionWorld& world,
                                         const ManipulationSettings& settings, const Instance& instance, unsigned seed,
                                         std::shared_ptr<StaticEdgeVerdicts> statics)
    : roadmap_(roadmap),
      world_(world),
      motion_(settings.motion),
      instance_(instance),
      seed_(seed),
      roadmap_planner_(roadmap, world, settings.roadmap_query, settings.collision,
                       standardHeldObject(world.scene(), settings.grasp), std::move(statics)),
      sampling_planner_(roadmap_planner_.checker(), seed),
      grasp_generator_(world, settings.grasp, settings.collision),
      start_grasps_(instance.size()),
      start_grasps_ready_(instance.size(), 0),
      rng_(seed) {
  std::vector<Eigen::Vector2d> starts;
  for (const ObjectSpec& o : instance.objects) starts.push_back(o.start);
  roadmap_planner_.setOffGridObjects(starts);
}

const MotionStats& ManipulationPlanner::stats() const {
  stats_.motion_queries = roadmap_planner_.counters().queries;
  stats_.collision_checks = roadmap_planner_.counters().collision_checks;
  stats_.sampling_queries = sampling_planner_.queries();
  stats_.sampling_solved = sampling_planner_.solved();
  return stats_;
}

const PositionGrasps& ManipulationPlanner::graspsAt(int object, int16_t where, const Deadline& deadline) {
  if (where >= 0) return roadmap_.cell_grasps[where];
  if (!start_grasps_ready_[object]) {
    start_grasps_[object] = grasp_generator_.generateAmong(instance_.objects[object].start, seed_ * 104729u + object,
                                                           roadmap_.cell_grasps, deadline);
    start_grasps_ready_[object] = !deadline.expired();
  }
  return start_grasps_[object];
}

std::vector<CellMask> ManipulationPlanner::graspCells(int object, int16_t where) {
  std::vector<CellMask> out;
  for (const Grasp& g : graspsAt(object, where).grasps) out.push_back(g.allCells() | g.holding_cells);
  return out;
}

std::vector<uint32_t> ManipulationPlanner::graspStartBlockers(int object, int16_t where) {
  // The ways move() checks for every grasp (in empty-handed, out with the object; placing is the
  // same pair reversed), each against one other object at its start.
  auto blockersOf = [&](int except) {
    std::vector<uint32_t> out;
    for (const Grasp& g : graspsAt(object, where).grasps) {
      uint32_t blockers = 0;
      for (int j = 0; j < instance_.size(); ++j) {
        if (j == except) continue;
        const SceneObjects alone{&instance_.objects[j].start, 1, CellMask(), 0};
        if (!graspWayClear(g, alone, false) || !graspWayClear(g, alone, true)) blockers |= 1u << j;
      }
      out.push_back(blockers);
    }
    return out;
  };
  if (where < 0) return blockersOf(object);
  if (cell_start_blockers_.empty()) cell_start_blockers_.resize(roadmap_.cell_grasps.size());
  std::vector<uint32_t>& cached = cell_start_blockers_[static_cast<std::size_t>(where)];
  if (cached.size() != graspsAt(object, where).grasps.size()) cached = blockersOf(-1);
  std::vector<uint32_t> out = cached;
  for (uint32_t& b : out) b &= ~(1u << object);
  return out;
}

bool ManipulationPlanner::exact(const JointVector& a, const JointVector& b, const SceneObjects& objects, bool holding) {
  // Grasp approaches were checked against shelf and arm, with and without the object in hand,
  // when the grasps were made: only the objects remain.
  return roadmap_planner_.checker().segmentValid(a, b, objects, holding, MotionChecker::Statics::None);
}

bool ManipulationPlanner::graspWayClear(const Grasp& g, const SceneObjects& objects, bool holding) {
  return exact(g.q_pregrasp, g.q_lifted, objects, holding) && exact(g.q_lifted, g.q_grasp, objects, holding);
}

bool ManipulationPlanner::transit(const Arrangement& before, const JointVector& q, const JointVector& to,
                                  const SceneObjects& objects, const Deadline& deadline,
                                  std::vector<JointVector>& path) {
  if (roadmap_planner_.query(q, to, objects, MotionMode::Transit, deadline, path)) return true;
  if (!(home_way_.before == before && home_way_.q == q)) {
    home_way_.before = before;
    home_way_.q = q;
    home_way_.found = roadmap_planner_.query(q, home(), objects, MotionMode::Transit, deadline, home_way_.path);
  }
  if (!home_way_.found || !roadmap_planner_.query(home(), to, objects, MotionMode::Transit, deadline, path))
    return false;
  path.insert(path.begin(), home_way_.path.begin(), home_way_.path.end() - 1);
  return true;
}

bool ManipulationPlanner::sampledPath(const JointVector& from, const JointVector& to, const SceneObjects& objects,
                                      bool holding, const Deadline& deadline, std::vector<JointVector>& path) {
  if (!thorough_ || sampling_left_ <= 0 || deadline.expired()) return false;
  --sampling_left_;
  return sampling_planner_.plan(from, to, objects, holding, motion_.sampling_samples, deadline, path);
}

ManipulationPlanner::MoveScene::MoveScene(const Scene& scene, const Instance& instance, const Arrangement& before,
                                          int object, int16_t target)
    : object(object), from(before.where[object]), to(target) {
  // Objects on cells are seen by the labels through their cells; objects still at their
  // (off-grid) starts through the roadmap planner's exact per-object verdicts.
  std::array<Eigen::Vector2d, kMaxObjects> others;
  const SceneObjects rest = objectsOf(scene, instance, before, object, others);
  const int n = rest.count;
  std::copy(others.begin(), others.begin() + n, xy.begin());
  std::copy(others.begin(), others.begin() + n, xy_after.begin());
  occupied = rest.occupied;
  const uint32_t off_grid = rest.off_grid;
  const int16_t where = before.where[object];
  const CellMask own = where >= 0 ? CellMask().set(where) : CellMask();
  const uint32_t own_off_grid = where >= 0 ? 0u : 1u << object;
  xy[n] = positionOf(scene, instance, before, object);
  xy_after[n] = scene.grid.center(target);
  with_self = {xy.data(), n + 1, occupied | own, off_grid | own_off_grid};
  without_self = {xy.data(), n, occupied, off_grid};
  after = {xy_after.data(), n + 1, occupied | CellMask().set(target), off_grid};
}

void ManipulationPlanner::smooth(Solution& s, const Arrangement& start, const Deadline& deadline) {
  const int iterations = motion_.shortcut_iterations;
  Arrangement a = start;
  for (Motion& m : s.motions) {
    const MoveScene ms(world_.scene(), instance_, a, m.object, m.to);
    for (TrajectorySegment& seg : m.segments) {
      if (deadline.expired()) return;
      if (seg.kind == TrajectorySegment::Kind::Transit) {
        roadmap_planner_.shortcut(seg.waypoints, ms.with_self, false, iterations, rng_);
      } else if (seg.kind == TrajectorySegment::Kind::Transfer && seg.waypoints.size() > 3) {
        // From the pre-grasp on: the straight retreat with the object before it stays as it is.
        std::vector<JointVector> path(seg.waypoints.begin() + 1, seg.waypoints.end());
        roadmap_planner_.shortcut(path, ms.without_self, true, iterations, rng_);
        path.insert(path.begin(), seg.waypoints.front());
        seg.waypoints = std::move(path);
      }
    }
    a.where[m.object] = m.to;
  }
}

std::vector<int> ManipulationPlanner::clearPlaceGrasps(const PositionGrasps& places, const MoveScene& ms) {
  std::vector<int> place_ok;
  for (int h = 0; h < static_cast<int>(places.grasps.size()); ++h) {
    const Grasp& g = places.grasps[h];
    if (intersects(g.allCells() | g.holding_cells, ms.occupied)) continue;
    if (!graspWayClear(g, ms.without_self, true) || !graspWayClear(g, ms.after, false)) continue;
    place_ok.push_back(h);
  }
  return place_ok;
}

bool ManipulationPlanner::wayOut(const Grasp& p, const MoveScene& ms, const Deadline& deadline,
                                 std::vector<JointVector>& retreat) {
  retreat = {p.q_grasp, p.q_lifted, p.q_pregrasp};
  if (roadmap_planner_.query(p.q_pregrasp, home(), ms.after, MotionMode::Transit, deadline, escape_path_)) return true;
  for (int i = static_cast<int>(transfer_path_.size()) - 2; i >= 0 && !deadline.expired(); --i) {
    if (!exact(retreat.back(), transfer_path_[i], ms.after, false)) return false;
    retreat.push_back(transfer_path_[i]);
    if (roadmap_planner_.query(retreat.back(), home(), ms.after, MotionMode::Transit, deadline, escape_path_))
      return true;
  }
  return false;
}

ManipulationPlanner::PlaceOutcome ManipulationPlanner::placeFrom(const Grasp& g, const PositionGrasps& places,
                                                                 std::vector<int> place_order, const MoveScene& ms,
                                                                 const Deadline& deadline, Motion& out,
                                                                 const char*& stage) {
  std::sort(place_order.begin(), place_order.end(), [&](int a, int b) {
    return (places.grasps[a].q_pregrasp - g.q_pregrasp).norm() < (places.grasps[b].q_pregrasp - g.q_pregrasp).norm();
  });
  for (int h : place_order) {
    if (deadline.expired()) return PlaceOutcome::TimeLimit;
    const Grasp& p = places.grasps[h];
    if (!roadmap_planner_.query(g.q_pregrasp, p.q_pregrasp, ms.without_self, MotionMode::Transfer, deadline,
                                transfer_path_) &&
        !sampledPath(g.q_pregrasp, p.q_pregrasp, ms.without_self, true, deadline, transfer_path_)) {
      stage = "no transfer path to the target";
      continue;
    }
    std::vector<JointVector> transfer{g.q_lifted};
    transfer.insert(transfer.end(), transfer_path_.begin(), transfer_path_.end());
    using Kind = TrajectorySegment::Kind;
    out = Motion();
    out.object = ms.object;
    out.from = ms.from;
    out.to = ms.to;
    out.segments.push_back(segment(Kind::Transit, false, transit_path_));
    out.segments.push_back(segment(Kind::Approach, false, {g.q_pregrasp, g.q_lifted, g.q_grasp}));
    out.segments.push_back(segment(Kind::Lift, true, {g.q_grasp, g.q_lifted}));
    out.segments.push_back(segment(Kind::Transfer, true, transfer));
    out.segments.push_back(segment(Kind::Place, true, {p.q_pregrasp, p.q_lifted}));
    out.segments.push_back(segment(Kind::Lower, true, {p.q_lifted, p.q_grasp}));
    std::vector<JointVector> retreat;
    if (!wayOut(p, ms, deadline, retreat)) {
      stage = "no way out after placing";
      continue;
    }
    out.segments.push_back(segment(Kind::Retreat, false, retreat));
    return PlaceOutcome::Placed;
  }
  return PlaceOutcome::NotPlaced;
}

bool ManipulationPlanner::move(const Arrangement& before, int object, int16_t target, const JointVector& q_start,
                               const Deadline& deadline, Motion& out, std::string* why) {
  const Scene& scene = world_.scene();
  ++stats_.moves_planned;
  auto fail = [&](const char* stage) {
    ++stats_.moves_failed;
    if (why) *why = stage;
    return false;
  };
  sampling_left_ = motion_.sampling_queries_per_move;
  const MoveScene ms(scene, instance_, before, object, target);
  const PositionGrasps& picks = graspsAt(object, ms.from);
  const PositionGrasps& places = roadmap_.cell_grasps[target];
  if (picks.grasps.empty()) return fail("no grasp where the object stands");
  if (places.grasps.empty()) return fail("no grasp at the target");
  // Place grasps whose labels are clear of the objects on cells and whose straight motions pass
  // the exact check (which sees the off-grid objects too).
  const std::vector<int> place_ok = clearPlaceGrasps(places, ms);
  if (place_ok.empty()) return fail("every grasp at the target is blocked");

  // Pick grasps, nearest pre-grasp first.
  std::vector<int> order(picks.grasps.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return (picks.grasps[a].q_pregrasp - q_start).norm() < (picks.grasps[b].q_pregrasp - q_start).norm();
  });
  const char* stage = "every grasp of the object is blocked";
  for (int k : order) {
    if (deadline.expired()) return fail("time limit");
    const Grasp& g = picks.grasps[k];
    if (intersects(g.allCells() | g.holding_cells, ms.occupied)) continue;
    if (!graspWayClear(g, ms.with_self, false) || !graspWayClear(g, ms.without_self, true)) continue;
    if (!transit(before, q_start, g.q_pregrasp, ms.with_self, deadline, transit_path_) &&
        !sampledPath(q_start, g.q_pregrasp, ms.with_self, false, deadline, transit_path_)) {
      stage = "no transit path to a pre-grasp";
      continue;
    }
    switch (placeFrom(g, places, place_ok, ms, deadline, out, stage)) {
      case PlaceOutcome::Placed: return true;
      case PlaceOutcome::TimeLimit: return fail("time limit");
      case PlaceOutcome::NotPlaced: break;
    }
  }
  return fail(stage);
}

}  // namespace shelf
