// The labeled roadmap on a small roadmap (300 sampled nodes, built once per run):
// sound labels, CSR consistency, queries that respect the occupied cells, blocked goals, and
// the cache file (bit-identical round trip; truncated, altered and stale files rejected; a
// writer killed mid-write, concurrent writers, a failed write, an unwritable folder).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <random>
#include <set>

#include "shelf_rearrangement/collision/collision_world.h"
#include "shelf_rearrangement/grasps/grasp_set.h"
#include "shelf_rearrangement/roadmap/roadmap_planner.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/task/planning.h"
#include "shelf_rearrangement/util/interpolation.h"
#include "shelf_rearrangement/util/units.h"
#include "small_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

std::vector<char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeBytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Grid neighbours (8-connected) of a cell.
std::vector<int> neighbours(const CellGrid& g, int cell) {
  std::vector<int> out;
  const int r = g.rowOf(cell), c = g.colOf(cell);
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (!dr && !dc) continue;
      const int rr = r + dr, cc = c + dc;
      if (rr >= 0 && rr < g.rows() && cc >= 0 && cc < g.cols()) out.push_back(g.index(rr, cc));
    }
  return out;
}

// The edge joining nodes a and b, or -1.
int edgeBetween(const LabeledRoadmap& rm, int a, int b) {
  for (int h = rm.offsets[a]; h < rm.offsets[a + 1]; ++h)
    if (rm.targets[h] == b) return rm.edge_of[h];
  return -1;
}

void expectSameGrasps(const PositionGrasps& a, const PositionGrasps& b) {
  EXPECT_EQ(a.xy, b.xy);
  EXPECT_EQ(a.cell, b.cell);
  EXPECT_EQ(a.footprint, b.footprint);
  EXPECT_EQ(a.failure, b.failure);
  test::expectEachSame(a.grasps, b.grasps, [](const Grasp& g, const Grasp& h) {
    EXPECT_EQ(g.yaw, h.yaw);
    EXPECT_EQ(g.q_grasp, h.q_grasp);
    EXPECT_EQ(g.q_pregrasp, h.q_pregrasp);
    EXPECT_EQ(g.grasp_cells, h.grasp_cells);
    EXPECT_EQ(g.pregrasp_cells, h.pregrasp_cells);
    EXPECT_EQ(g.approach_cells, h.approach_cells);
    EXPECT_EQ(g.holding_cells, h.holding_cells);
  });
}

void expectSameRoadmap(const LabeledRoadmap& a, const LabeledRoadmap& b) {
  EXPECT_EQ(a.dof, b.dof);
  EXPECT_EQ(a.configs, b.configs);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.targets, b.targets);
  EXPECT_EQ(a.edge_of, b.edge_of);
  EXPECT_EQ(a.edge_length, b.edge_length);
  EXPECT_EQ(a.holdable, b.holdable);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_TRUE(a.transit == b.transit);
  EXPECT_TRUE(a.transfer == b.transfer);
  EXPECT_EQ(a.home_node, b.home_node);
  EXPECT_EQ(a.pregrasp_node, b.pregrasp_node);
  test::expectEachSame(a.cell_grasps, b.cell_grasps, expectSameGrasps);
}

// Pieces of paths checked against the shelf, and those closer to it than the safety margin.
struct PieceCounts {
  int all = 0, within_margin = 0;
};

class Roadmap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test::smallRoadmap(); }

  // Objects at the centres of the cells `on` keeps, their positions in xy (which must outlive
  // them).
  template <class Keep>
  SceneObjects objectsOnCells(Keep on, std::vector<Eigen::Vector2d>& xy) const {
    SceneObjects objects;
    for (int k = 0; k < s.grid.size(); ++k) {
      if (!on(k)) continue;
      xy.push_back(s.grid.center(k));
      objects.occupied.set(k);
    }
    objects.xy = xy.data();
    objects.count = static_cast<int>(xy.size());
    return objects;
  }

  // A path from `from` to `to` (none when empty): each piece clear of the objects (and the held
  // object of the shelf and arm) at the check step, which the query guarantees, and of real
  // contact between the robot and the shelf at 0.5 deg; pieces closer than the margin counted.
  void checkPieces(RoadmapPlanner& planner, CollisionWorld& world, const JointVector& from, const JointVector& to,
                   const std::vector<JointVector>& path, const SceneObjects& objects, bool holding,
                   const std::string& query, PieceCounts& counts) const {
    if (path.empty()) return;
    EXPECT_EQ(path.front(), from);
    EXPECT_EQ(path.back(), to);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      EXPECT_TRUE(planner.segmentValid(path[i], path[i + 1], objects, holding,
                                       holding ? RoadmapPlanner::Statics::HeldOnly : RoadmapPlanner::Statics::None))
          << query << " piece " << i;
      // Robot against the shelf: roadmap edges are checked at the edge step (2 deg) only;
      // count pieces closer than the margin at 0.5 deg, and require no real contact.
      const JointVector &qa = path[i], &qb = path[i + 1];
      const int n = interpolationSegments(qa, qb, c.collision.check_step);
      bool margin_ok = true, contact_free = true;
      for (int k = 0; k <= n; ++k) {
        world.setConfiguration(qa + (qb - qa) * (static_cast<double>(k) / n));
        margin_ok = margin_ok && world.robotValid(c.collision.safety_margin);
        contact_free = contact_free && world.robotValid(0.0);
      }
      counts.all += 1;
      counts.within_margin += !margin_ok;
      EXPECT_TRUE(contact_free) << query << " piece " << i << " touches the shelf or itself";
    }
  }

  // A labelled path through the roadmap: consecutive waypoints are nodes joined by an edge whose
  // label (transfer when holding) holds no occupied cell.
  void checkEdgeLabels(const std::vector<JointVector>& path, const SceneObjects& objects, bool holding,
                       int& edges_checked) const {
    std::map<std::vector<double>, int> node_of;
    for (int v = 0; v < rm.nodeCount(); ++v)
      node_of[std::vector<double>(rm.node(v).data(), rm.node(v).data() + rm.dof)] = v;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const auto u = node_of.find(std::vector<double>(path[i].data(), path[i].data() + rm.dof));
      const auto w = node_of.find(std::vector<double>(path[i + 1].data(), path[i + 1].data() + rm.dof));
      ASSERT_TRUE(u != node_of.end() && w != node_of.end()) << "waypoint not a roadmap node";
      const int e = edgeBetween(rm, u->second, w->second);
      ASSERT_GE(e, 0) << "consecutive nodes " << u->second << ", " << w->second << " are not joined by an edge";
      ++edges_checked;
      // The first and last pieces join start and goal to the roadmap: when these are nodes
      // whose own edges are blocked, the join may be a straight motion to a neighbour, judged
      // by the exact check of the pieces rather than by the label of the edge between them.
      if (i == 0 || i + 2 == path.size()) continue;
      const CellMask& label = holding ? rm.transfer[e] : rm.transit[e];
      EXPECT_FALSE(intersects(label, objects.occupied)) << "edge " << e << " carries an occupied cell";
      if (holding) {
        EXPECT_TRUE(rm.holdable[e]) << "transfer through non-holdable edge " << e;
      }
    }
  }

  // The cache key of the small roadmap.
  static uint64_t smallSourceHash() { return sourceHash(test::smallConfig().roadmapInputs(), *test::robot()); }

  // For the tests that build a roadmap while they run (a rebuild, a planner without a cache):
  // two grasp yaws and 50 samples build in a few seconds (the small roadmap: about 30), and
  // still plan a 4-object instance. Built once per process, with no cache file.
  static const Config& tinyConfig() {
    static const Config tiny = [] {
      Config t = test::smallConfig();
      t.grasp.approach_yaws = {0.0, 15 * kDegToRad};
      t.roadmap.nodes = 50;
      return t;
    }();
    return tiny;
  }
  static const LabeledRoadmap& tinyRoadmap() {
    static const LabeledRoadmap tiny = buildRoadmap(tinyConfig().roadmapInputs(), test::robot(), 0, {});
    return tiny;
  }
  const Config& c = test::smallConfig();
  const Scene& s = c.scene;
  const LabeledRoadmap& rm = test::smallRoadmap();
};

}  // namespace

// An edge not labelled with a cell is collision-free, replayed at 0.5 deg, with an
// object standing at that cell; the same for transfer labels with the standard held object.
TEST_F(Roadmap, LabelsAreSound) {
  CollisionWorld world(s, test::robot(), c.ik);
  const HeldObject held = test::heldObject();
  const double step = 0.5 * M_PI / 180.0;
  const int cells = s.grid.size();
  std::mt19937_64 rng(20261212);
  std::uniform_int_distribution<int> pick_edge(0, rm.edgeCount() - 1), pick_cell(0, cells - 1);

  long pairs = 0, positive[2] = {0, 0}, checked[2] = {0, 0}, false_negatives[2] = {0, 0}, configs = 0;
  constexpr int kEdges = 400, kCellsPerEdge = 26;
  for (int i = 0; i < kEdges; ++i) {
    const int e = pick_edge(rng);
    // Half the cells uniform, half next to the cells the label holds (the boundary, where a
    // label too tight would show).
    std::vector<int> sample;
    std::vector<int> boundary;
    for (int c = 0; c < cells; ++c)
      if (rm.transfer[e].test(c))
        for (int nb : neighbours(s.grid, c))
          if (!rm.transit[e].test(nb) || !rm.transfer[e].test(nb)) boundary.push_back(nb);
    for (int j = 0; j < kCellsPerEdge; ++j)
      sample.push_back(j % 2 == 0 || boundary.empty() ? pick_cell(rng) : boundary[rng() % boundary.size()]);

    const auto [a, b] = rm.edges[e];
    const JointVector qa = rm.nodeConfig(a), qb = rm.nodeConfig(b);
    const int n = interpolationSegments(qa, qb, step);
    for (int mode = 0; mode < 2; ++mode) {
      const bool transfer = mode == 1;
      if (transfer && !rm.holdable[e]) continue;  // never used with an object in hand
      const CellMask& label = transfer ? rm.transfer[e] : rm.transit[e];
      std::vector<int> unlabelled;
      for (int c : sample) {
        ++pairs;
        if (label.test(c)) {
          ++positive[mode];
        } else {
          unlabelled.push_back(c);
          ++checked[mode];
        }
      }
      std::vector<uint8_t> hit(unlabelled.size(), 0);
      for (int k = 0; k <= n; ++k) {
        world.setConfiguration(qa + (qb - qa) * (static_cast<double>(k) / n), transfer ? &held : nullptr);
        ++configs;
        for (std::size_t u = 0; u < unlabelled.size(); ++u) {
          const Eigen::Vector2d xy = s.grid.center(unlabelled[u]);
          if (!hit[u] && !world.clearOfObjects(&xy, 1, c.collision.safety_margin)) hit[u] = 1;
        }
      }
      for (std::size_t u = 0; u < unlabelled.size(); ++u)
        if (hit[u]) {
          ++false_negatives[mode];
          ADD_FAILURE() << (transfer ? "transfer" : "transit") << " label of edge " << e << " misses cell "
                        << unlabelled[u];
        }
    }
  }
  std::cout << "[labels] pairs " << pairs << "; transit: checked (unlabelled) " << checked[0] << ", positive "
            << positive[0] << ", false negatives " << false_negatives[0] << "; transfer: checked " << checked[1]
            << ", positive " << positive[1] << ", false negatives " << false_negatives[1] << "; configurations "
            << configs << "\n";
  EXPECT_GE(pairs, 10000);
  EXPECT_GE(checked[0] + checked[1], 10000);
  EXPECT_GT(positive[0], 0);  // the labels are not all empty
  EXPECT_EQ(false_negatives[0], 0);
  EXPECT_EQ(false_negatives[1], 0);
}

TEST_F(Roadmap, CsrIsConsistent) {
  const int n = rm.nodeCount(), m = rm.edgeCount();
  ASSERT_EQ(rm.dof, test::robot()->dof());
  ASSERT_EQ(rm.configs.size(), static_cast<std::size_t>(n) * rm.dof);
  EXPECT_GT(n, test::kSmallRoadmapNodes / 2);
  EXPECT_GT(m, n);
  ASSERT_EQ(rm.offsets.size(), static_cast<std::size_t>(n) + 1);
  EXPECT_EQ(rm.offsets.front(), 0);
  EXPECT_EQ(rm.offsets.back(), 2 * m);
  ASSERT_EQ(rm.targets.size(), static_cast<std::size_t>(2 * m));
  ASSERT_EQ(rm.edge_of.size(), static_cast<std::size_t>(2 * m));
  ASSERT_EQ(rm.edge_length.size(), static_cast<std::size_t>(m));
  ASSERT_EQ(rm.transit.size(), static_cast<std::size_t>(m));
  ASSERT_EQ(rm.transfer.size(), static_cast<std::size_t>(m));
  ASSERT_EQ(rm.holdable.size(), static_cast<std::size_t>(m));
  ASSERT_EQ(rm.half_transit.size(), static_cast<std::size_t>(2 * m));
  ASSERT_EQ(rm.half_transfer.size(), static_cast<std::size_t>(2 * m));
  for (int v = 0; v < n; ++v) ASSERT_LE(rm.offsets[v], rm.offsets[v + 1]);
  for (int h = 0; h < 2 * m; ++h) {
    ASSERT_EQ(rm.half_transit[h], rm.transit[rm.edge_of[h]]) << "half-edge " << h;
    ASSERT_EQ(rm.half_transfer[h], rm.transfer[rm.edge_of[h]]) << "half-edge " << h;
  }

  std::vector<int> seen(m, 0);
  for (int v = 0; v < n; ++v)
    for (int h = rm.offsets[v]; h < rm.offsets[v + 1]; ++h) {
      const int u = rm.targets[h], e = rm.edge_of[h];
      ASSERT_GE(e, 0);
      ASSERT_LT(e, m);
      const auto [a, b] = rm.edges[e];
      EXPECT_TRUE((a == v && b == u) || (a == u && b == v)) << "half-edge " << h << " of node " << v;
      ++seen[e];
    }
  std::set<std::pair<int, int>> unique;
  CellMask outside;
  for (int c = s.grid.size(); c < static_cast<int>(kMaxCells); ++c) outside.set(c);
  long holdable = 0;
  for (int e = 0; e < m; ++e) {
    const auto [a, b] = rm.edges[e];
    EXPECT_EQ(seen[e], 2) << "edge " << e;  // once in each endpoint's adjacency
    EXPECT_NE(a, b);
    EXPECT_TRUE(unique.insert({std::min(a, b), std::max(a, b)}).second) << "duplicate edge " << e;
    EXPECT_NEAR(rm.edge_length[e], (rm.node(a) - rm.node(b)).norm(), 1e-5);
    EXPECT_EQ((rm.transit[e] & ~rm.transfer[e]).count(), 0u) << "transit label not inside transfer, edge " << e;
    EXPECT_FALSE(intersects(rm.transfer[e], outside));
    EXPECT_LE(rm.holdable[e], 1);
    holdable += rm.holdable[e];
  }
  EXPECT_GT(holdable, 0);
  EXPECT_LT(holdable, m);  // some edges cannot carry the object (e.g. through the shelf's front)

  // Nodes: home first, every pre-grasp a node with the grasp's configuration, all valid.
  EXPECT_EQ(rm.nodeConfig(rm.home_node), test::robot()->home());
  ASSERT_EQ(rm.cell_grasps.size(), static_cast<std::size_t>(s.grid.size()));
  ASSERT_EQ(rm.pregrasp_node.size(), rm.cell_grasps.size());
  for (int c = 0; c < s.grid.size(); ++c) {
    EXPECT_EQ(rm.cell_grasps[c].cell, c);
    ASSERT_EQ(rm.pregrasp_node[c].size(), rm.cell_grasps[c].grasps.size());
    for (std::size_t g = 0; g < rm.pregrasp_node[c].size(); ++g) {
      const int v = rm.pregrasp_node[c][g];
      ASSERT_GE(v, 0);
      ASSERT_LT(v, n);
      EXPECT_EQ(rm.nodeConfig(v), rm.cell_grasps[c].grasps[g].q_pregrasp);
    }
  }
  CollisionWorld world(s, test::robot(), c.ik);
  for (int v = 0; v < n; ++v) {
    world.setConfiguration(rm.nodeConfig(v));
    EXPECT_TRUE(world.robotValid(c.collision.safety_margin)) << "node " << v;
  }
}

// Random queries in random arrangements: labelled paths never use an edge whose label meets an
// occupied cell, pass the exact check piecewise, and the non-labelled mode on the same roadmap
// succeeds wherever the labelled one does.
TEST_F(Roadmap, QueriesRespectMasks) {
  CollisionWorld world(s, test::robot(), c.ik);
  RoadmapPlanner labeled(rm, world, c.roadmap_query, c.collision, test::heldObject()),
      plain(rm, world, c.roadmap_query, c.collision, test::heldObject());
  plain.setLabeled(false);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick_node(0, rm.nodeCount() - 1), pick_cell(0, s.grid.size() - 1);
  const int bound = 2 * (c.roadmap_query.max_lazy_repairs + 1);  // two passes: node alone, widened

  int solved[2][2] = {{0, 0}, {0, 0}}, tried[2] = {0, 0}, labeled_only_fail = 0, edges_checked = 0;
  PieceCounts pieces;
  int plain_timeouts = 0;
  constexpr int kQueries = 12;
  constexpr double kPlainLimit = 8.0;  // the non-labelled mode checks every expanded edge exactly
  for (int mode_i = 0; mode_i < 2; ++mode_i) {
    const MotionMode mode = mode_i == 0 ? MotionMode::Transit : MotionMode::Transfer;
    const bool holding = mode == MotionMode::Transfer;
    for (int q = 0; q < kQueries; ++q) {
      std::vector<Eigen::Vector2d> xy;
      const int count = 4 + static_cast<int>(rng() % 6);
      std::set<int> cells;
      while (static_cast<int>(cells.size()) < count) cells.insert(pick_cell(rng));
      const SceneObjects objects = objectsOnCells([&](int k) { return cells.count(k) > 0; }, xy);
      const int a = pick_node(rng), b = pick_node(rng);
      const JointVector from = rm.nodeConfig(a), to = rm.nodeConfig(b);
      ++tried[mode_i];

      std::vector<JointVector> path, plain_path;
      const long before = labeled.counters().searches;
      const bool ok = labeled.query(from, to, objects, mode, Deadline::in(30), path);
      EXPECT_LE(labeled.counters().searches - before, bound);
      const Deadline plain_deadline = Deadline::in(kPlainLimit);
      const bool plain_ok = plain.query(from, to, objects, mode, plain_deadline, plain_path);
      const bool plain_timed_out = !plain_ok && plain_deadline.expired();
      plain_timeouts += plain_timed_out;
      solved[mode_i][0] += ok;
      solved[mode_i][1] += plain_ok;
      if (ok && !plain_ok && !plain_timed_out)
        ADD_FAILURE() << "labelled query " << q << " found a path the non-labelled mode did not";
      if (!ok && plain_ok) ++labeled_only_fail;
      const std::string query = "query " + std::to_string(q);
      checkPieces(labeled, world, from, to, path, objects, holding, query + " (labelled)", pieces);
      checkPieces(labeled, world, from, to, plain_path, objects, holding, query + " (non-labelled)", pieces);
      if (!ok || path.size() == 2) continue;  // a direct motion uses no roadmap edge
      ASSERT_NO_FATAL_FAILURE(checkEdgeLabels(path, objects, holding, edges_checked));
    }
  }
  std::cout << "[queries] transit: labelled " << solved[0][0] << "/" << tried[0] << ", non-labelled " << solved[0][1]
            << "/" << tried[0] << "; transfer: labelled " << solved[1][0] << "/" << tried[1] << ", non-labelled "
            << solved[1][1] << "/" << tried[1] << "; labelled stricter in " << labeled_only_fail
            << "; roadmap edges on labelled paths checked " << edges_checked << "; non-labelled time-outs ("
            << kPlainLimit << " s) " << plain_timeouts << "; path pieces " << pieces.all
            << " of which closer than the safety margin to shelf/self at 0.5 deg: " << pieces.within_margin << "\n";
  EXPECT_GT(solved[0][0], kQueries / 3);  // the test exercises real paths
  EXPECT_GT(edges_checked, 0);
}

// Objects off the grid (instance starts): the kept per-(edge, mode, object) verdicts agree with
// a fresh exact check of that object alone, and paths planned among off-grid objects pass the
// exact check against all of them. Also reports how many more queries succeed than when every
// off-grid object blocks all the cells it overlaps (the conservative reading of the labels).
TEST_F(Roadmap, OffGridObjectsAreJudgedExactly) {
  CollisionWorld world(s, test::robot(), c.ik);
  RoadmapPlanner planner(rm, world, c.roadmap_query, c.collision, test::heldObject()),
      conservative(rm, world, c.roadmap_query, c.collision, test::heldObject());
  const Instance inst = generateInstance(s, 8, 3);
  std::vector<Eigen::Vector2d> starts;
  for (const ObjectSpec& o : inst.objects) starts.push_back(o.start);
  planner.setOffGridObjects(starts);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> pick_edge(0, rm.edgeCount() - 1), pick_node(0, rm.nodeCount() - 1);

  int touching = 0;
  for (int i = 0; i < 150; ++i) {
    const int e = pick_edge(rng);
    const auto [a, b] = rm.edges[e];
    for (const MotionMode mode : {MotionMode::Transit, MotionMode::Transfer})
      for (int k = 0; k < inst.size(); ++k) {
        const SceneObjects one{&starts[k], 1, CellMask()};
        const bool fresh = planner.segmentValid(rm.nodeConfig(a), rm.nodeConfig(b), one, mode == MotionMode::Transfer,
                                                RoadmapPlanner::Statics::None);
        EXPECT_EQ(planner.offGridClear(e, mode, k), fresh) << "edge " << e << " object " << k;
        EXPECT_EQ(planner.offGridClear(e, mode, k), fresh) << "kept verdict, edge " << e << " object " << k;
        touching += !fresh;
      }
  }
  EXPECT_GT(touching, 0) << "no sampled edge touches any object: the comparison above shows nothing";

  SceneObjects exact{starts.data(), static_cast<int>(starts.size()), CellMask()};
  exact.off_grid = (1u << inst.size()) - 1;
  SceneObjects cells{starts.data(), static_cast<int>(starts.size()), occupiedCells(s, inst, Arrangement::start(inst))};
  int solved = 0, solved_conservative = 0, queries = 0;
  for (const MotionMode mode : {MotionMode::Transit, MotionMode::Transfer})
    for (int q = 0; q < 15; ++q) {
      const JointVector from = rm.nodeConfig(pick_node(rng)), to = rm.nodeConfig(pick_node(rng));
      std::vector<JointVector> path, other;
      const bool ok = planner.query(from, to, exact, mode, Deadline::in(30), path);
      const bool ok_conservative = conservative.query(from, to, cells, mode, Deadline::in(30), other);
      solved_conservative += ok_conservative;
      ++queries;
      solved += ok;
      for (std::size_t i = 0; ok && i + 1 < path.size(); ++i)
        EXPECT_TRUE(planner.segmentValid(path[i], path[i + 1], exact, mode == MotionMode::Transfer,
                                         RoadmapPlanner::Statics::None))
            << "query " << q << " piece " << i << " touches an off-grid object";
      // Given only by the cells they overlap, the objects stand on no cell of their own: the
      // labels do not answer for them and the path is checked against them exactly.
      for (std::size_t i = 0; ok_conservative && i + 1 < other.size(); ++i)
        EXPECT_TRUE(planner.segmentValid(other[i], other[i + 1], exact, mode == MotionMode::Transfer,
                                         RoadmapPlanner::Statics::None))
            << "query " << q << " piece " << i << " (objects as cells) touches an off-grid object";
    }
  EXPECT_GT(solved, 0);
  std::cout << "[off-grid] edge/object pairs touching " << touching << "; queries solved " << solved << "/" << queries
            << " (conservative cells: " << solved_conservative << ")\n";
}

// A goal inside a wall of objects: every cell but the goal's own is occupied, so the grasp
// configuration is free of objects but cannot be reached. The query fails, after no more A*
// searches than the lazy-repair bound allows.
TEST_F(Roadmap, BlockedGoalFailsWithinTheRepairBound) {
  CollisionWorld world(s, test::robot(), c.ik);
  RoadmapPlanner planner(rm, world, c.roadmap_query, c.collision, test::heldObject());
  const int bound = 2 * (c.roadmap_query.max_lazy_repairs + 1);  // two passes: node alone, widened
  const JointVector home = rm.nodeConfig(rm.home_node);
  const double margin = c.collision.safety_margin;
  int tested = 0;
  for (int c : {s.grid.index(3, 10), s.grid.index(2, 5), s.grid.index(4, 15)}) {
    ASSERT_FALSE(rm.cell_grasps[c].grasps.empty()) << "cell " << c;
    const Grasp& g = rm.cell_grasps[c].grasps.front();
    for (int variant = 0; variant < 2; ++variant) {
      // 0: the wall (all cells except c and those the arm touches at the grasp);
      // 1: the pre-grasp's own cells occupied (the goal configuration itself collides).
      std::vector<Eigen::Vector2d> xy;
      const SceneObjects objects = objectsOnCells(
          [&](int k) { return variant == 0 ? (k != c && !g.grasp_cells.test(k)) : g.pregrasp_cells.test(k); }, xy);
      if (xy.empty()) continue;
      const JointVector goal = variant == 0 ? g.q_grasp : g.q_pregrasp;
      if (variant == 0) {
        world.setConfiguration(goal);
        EXPECT_TRUE(world.clearOfObjects(objects.xy, objects.count, margin)) << "goal itself collides";
      }
      std::vector<JointVector> path;
      const long before = planner.counters().searches;
      EXPECT_FALSE(planner.query(home, goal, objects, MotionMode::Transit, Deadline::never(), path))
          << "cell " << c << " variant " << variant;
      EXPECT_TRUE(path.empty());
      EXPECT_LE(planner.counters().searches - before, bound);
      ++tested;
    }
  }
  EXPECT_GE(tested, 4);
}

// The nodes reachable from `from` over the edges whose transit label is free of `occupied` (a
// superset of those a query can use: the exact checks only take edges away).
int labelComponentSize(const LabeledRoadmap& rm, int from, const CellMask& occupied) {
  std::vector<char> seen(static_cast<std::size_t>(rm.nodeCount()), 0);
  std::vector<int> queue{from};
  seen[static_cast<std::size_t>(from)] = 1;
  for (std::size_t i = 0; i < queue.size(); ++i)
    for (int h = rm.offsets[queue[i]]; h < rm.offsets[queue[i] + 1]; ++h) {
      const int u = rm.targets[h];
      if (seen[static_cast<std::size_t>(u)] || intersects(rm.transit[rm.edge_of[h]], occupied)) continue;
      seen[static_cast<std::size_t>(u)] = 1;
      queue.push_back(u);
    }
  return static_cast<int>(queue.size());
}

// A pre-grasp boxed in by objects: the query fails after about as many steps as the boxed-in
// side has nodes (A* and the flood from the goal side take turns), not after A* has gone through
// everything it can reach from home.
TEST_F(Roadmap, BoxedInGoalFailsOnItsOwnSide) {
  CollisionWorld world(s, test::robot(), c.ik);
  RoadmapPlanner planner(rm, world, c.roadmap_query, c.collision, test::heldObject());
  std::map<std::vector<double>, int> node_of;
  for (int v = 0; v < rm.nodeCount(); ++v)
    node_of[std::vector<double>(rm.node(v).data(), rm.node(v).data() + rm.dof)] = v;
  const JointVector home = rm.nodeConfig(rm.home_node);
  int tested = 0;
  for (int c : {s.grid.index(3, 10), s.grid.index(2, 5), s.grid.index(4, 15)}) {
    ASSERT_FALSE(rm.cell_grasps[c].grasps.empty()) << "cell " << c;
    const Grasp& g = rm.cell_grasps[c].grasps.front();
    const auto node = node_of.find(std::vector<double>(g.q_pregrasp.data(), g.q_pregrasp.data() + rm.dof));
    ASSERT_TRUE(node != node_of.end()) << "the pre-grasp of cell " << c << " is a roadmap node";
    // Every cell holds an object except c and those the grasp and its pre-grasp touch.
    std::vector<Eigen::Vector2d> xy;
    const SceneObjects objects =
        objectsOnCells([&](int k) { return k != c && !g.grasp_cells.test(k) && !g.pregrasp_cells.test(k); }, xy);
    const int boxed_in = labelComponentSize(rm, node->second, objects.occupied);
    const int from_home = labelComponentSize(rm, rm.home_node, objects.occupied);
    std::cout << "[boxed in] cell " << c << ": " << boxed_in << " nodes on the pre-grasp's side, " << from_home
              << " on home's\n";
    if (from_home <= 4 * boxed_in) continue;  // the sides are alike: nothing to tell apart
    std::vector<JointVector> path;
    const long before = planner.counters().search_steps;
    EXPECT_FALSE(planner.query(home, g.q_pregrasp, objects, MotionMode::Transit, Deadline::never(), path))
        << "cell " << c;
    const long steps = planner.counters().search_steps - before;
    std::cout << "[boxed in] cell " << c << ": the failing query took " << steps << " steps\n";
    // Two passes (the node alone, then widened to nearby nodes), each at most twice the side.
    EXPECT_LE(steps, 2 * 2 * (boxed_in + 1)) << "cell " << c;
    ++tested;
  }
  EXPECT_GE(tested, 1);
}

TEST_F(Roadmap, CacheRoundTripIsBitIdentical) {
  const uint64_t hash = smallSourceHash();
  const std::string p1 = test::tempPath("rt1.bin"), p2 = test::tempPath("rt2.bin");
  saveRoadmap(rm, hash, p1);
  LabeledRoadmap loaded;
  std::string why;
  ASSERT_TRUE(loadRoadmap(p1, hash, rm.dof, loaded, why)) << why;
  saveRoadmap(loaded, hash, p2);
  const std::vector<char> b1 = readBytes(p1), b2 = readBytes(p2);
  ASSERT_GT(b1.size(), 1000u);
  EXPECT_TRUE(b1 == b2) << "re-saved cache differs";
  expectSameRoadmap(rm, loaded);
  // The fixture's own cache file is the same bytes.
  EXPECT_TRUE(readBytes(test::smallRoadmapCachePath()) == b1);
}

TEST_F(Roadmap, TruncatedAlteredAndStaleCachesAreRejected) {
  const uint64_t hash = smallSourceHash();
  const std::string good = test::tempPath("good.bin");
  saveRoadmap(rm, hash, good);
  const std::vector<char> bytes = readBytes(good);
  LabeledRoadmap out;
  std::string why;

  std::vector<char> cut(bytes.begin(), bytes.end() - 37);
  writeBytes(test::tempPath("truncated.bin"), cut);
  EXPECT_FALSE(loadRoadmap(test::tempPath("truncated.bin"), hash, rm.dof, out, why));
  EXPECT_NE(why.find("truncated"), std::string::npos) << why;

  std::vector<char> header_only(bytes.begin(), bytes.begin() + 20);
  writeBytes(test::tempPath("header.bin"), header_only);
  why.clear();
  EXPECT_FALSE(loadRoadmap(test::tempPath("header.bin"), hash, rm.dof, out, why));
  EXPECT_FALSE(why.empty());

  // One byte in the payload (after the 36-byte header: magic, version, hash, size, checksum).
  for (std::size_t at : {std::size_t(40), bytes.size() / 2, bytes.size() - 1}) {
    std::vector<char> altered = bytes;
    altered[at] ^= 0x10;
    writeBytes(test::tempPath("altered.bin"), altered);
    why.clear();
    EXPECT_FALSE(loadRoadmap(test::tempPath("altered.bin"), hash, rm.dof, out, why)) << "byte " << at;
    EXPECT_NE(why.find("damaged"), std::string::npos) << why;
  }

  saveRoadmap(rm, hash ^ 1u, test::tempPath("stale.bin"));
  why.clear();
  EXPECT_FALSE(loadRoadmap(test::tempPath("stale.bin"), hash, rm.dof, out, why));
  EXPECT_NE(why.find("stale"), std::string::npos) << why;
  // A config that differs in a roadmap parameter has another hash.
  const uint64_t default_hash = sourceHash(test::config().roadmapInputs(), *test::robot());
  EXPECT_NE(default_hash, hash);
  why.clear();
  EXPECT_FALSE(loadRoadmap(good, default_hash, rm.dof, out, why));
  EXPECT_NE(why.find("stale"), std::string::npos) << why;

  EXPECT_TRUE(loadRoadmap(good, hash, rm.dof, out, why)) << why;
}

// loadOrBuildRoadmap rebuilds when the cache is damaged: the rebuilt roadmap is the same
// (deterministic build) and the cache is rewritten good. One rebuild of the tiny roadmap.
TEST_F(Roadmap, DamagedCacheIsRebuilt) {
  const Config& tiny = tinyConfig();
  const LabeledRoadmap& tiny_rm = tinyRoadmap();
  const uint64_t hash = sourceHash(tiny.roadmapInputs(), *test::robot());
  const std::string path = test::tempPath("rebuild.bin");
  saveRoadmap(tiny_rm, hash, path);
  std::vector<char> bytes = readBytes(path);
  bytes[bytes.size() / 3] ^= 0x01;
  writeBytes(path, bytes);

  RoadmapBuildInfo info;
  std::string log;
  const LabeledRoadmap again = loadOrBuildRoadmap(
      tiny.roadmapInputs(), test::robot(), path, false, 0, [&](const std::string& m) { log += m; }, info);
  EXPECT_FALSE(info.loaded_from_cache);
  EXPECT_NE(info.cache_note.find("damaged"), std::string::npos) << info.cache_note;
  EXPECT_NE(log.find("warning"), std::string::npos);
  expectSameRoadmap(tiny_rm, again);

  RoadmapBuildInfo info2;
  loadOrBuildRoadmap(tiny.roadmapInputs(), test::robot(), path, false, 0, {}, info2);
  EXPECT_TRUE(info2.loaded_from_cache) << info2.cache_note;
}

// Any one byte of the 36-byte header altered: the file is rejected, never trusted and never
// thrown at the caller (a damaged size field must not turn into a huge allocation).
TEST_F(Roadmap, AlteredCacheHeaderIsRejected) {
  const uint64_t hash = smallSourceHash();
  const std::string good = test::tempPath("header_good.bin");
  saveRoadmap(rm, hash, good);
  const std::vector<char> bytes = readBytes(good);
  for (std::size_t at = 0; at < 36; ++at)
    for (const char bit : {char(0x01), char(0x80)}) {
      std::vector<char> altered = bytes;
      altered[at] ^= bit;
      writeBytes(test::tempPath("header_altered.bin"), altered);
      LabeledRoadmap out;
      std::string why;
      bool loaded = true;
      EXPECT_NO_THROW(loaded = loadRoadmap(test::tempPath("header_altered.bin"), hash, rm.dof, out, why))
          << "byte " << at;
      EXPECT_FALSE(loaded) << "byte " << at;
      EXPECT_FALSE(why.empty()) << "byte " << at;
    }
}

namespace {

namespace fs = std::filesystem;

// The writer's temporary files beside `cache` (named cache + ".tmp.<pid>.<random>").
std::vector<fs::path> tempFilesOf(const fs::path& cache) {
  std::vector<fs::path> out;
  const std::string prefix = cache.filename().string() + ".tmp.";
  for (const auto& e : fs::directory_iterator(cache.parent_path()))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path());
  return out;
}

}  // namespace

// A writer killed (SIGKILL) while it writes the cache: the cache's name holds either nothing or
// a whole, good file, and the part-written temporary file is not one the loader accepts. The
// child is forked with the small roadmap in memory and saves it over and over; the parent kills
// it as soon as it sees a temporary file that has grown but is not yet whole. Each attempt starts
// from an empty folder, so both outcomes (killed in the first write, or in a later one) occur.
TEST_F(Roadmap, WriterKilledMidWriteLeavesNoTrustedPartialFile) {
  const uint64_t hash = smallSourceHash();
  const auto whole = fs::file_size(test::smallRoadmapCachePath());
  int part_written = 0, no_cache = 0, good_cache = 0;
  for (int attempt = 0; attempt < 6; ++attempt) {
    const fs::path dir = test::tempPath("killed_" + std::to_string(attempt));
    fs::create_directories(dir);
    const fs::path cache = dir / "roadmap.bin";
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        for (;;) saveRoadmap(rm, hash, cache.string());
      } catch (...) {
      }
      _exit(2);
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    bool growing = false;
    while (!growing && std::chrono::steady_clock::now() < until)
      for (const fs::path& t : tempFilesOf(cache)) {
        std::error_code ec;
        const auto size = fs::file_size(t, ec);
        growing = growing || (!ec && size > 0 && size < whole);
      }
    kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer stopped by itself";

    LabeledRoadmap loaded;
    std::string why;
    if (fs::exists(cache)) {
      ++good_cache;
      ASSERT_TRUE(loadRoadmap(cache.string(), hash, rm.dof, loaded, why)) << why;
      expectSameRoadmap(rm, loaded);
      RoadmapBuildInfo info;
      expectSameRoadmap(rm, loadOrBuildRoadmap(c.roadmapInputs(), test::robot(), cache.string(), false, 0, {}, info));
      EXPECT_TRUE(info.loaded_from_cache) << info.cache_note;
    } else {
      ++no_cache;
      EXPECT_FALSE(loadRoadmap(cache.string(), hash, rm.dof, loaded, why));
      EXPECT_NE(why.find("no cache file"), std::string::npos) << why;
    }
    const std::vector<fs::path> temps = tempFilesOf(cache);
    EXPECT_LE(temps.size(), 1u) << "only the file being written when killed may be left";
    for (const fs::path& t : temps)
      if (fs::file_size(t) < whole) {
        ++part_written;
        why.clear();
        EXPECT_FALSE(loadRoadmap(t.string(), hash, rm.dof, loaded, why)) << t;
        EXPECT_FALSE(why.empty());
      }
    fs::remove_all(dir);
  }
  std::cout << "[killed writer] 6 kills: " << part_written << " left a part-written temporary file, " << no_cache
            << " no cache file, " << good_cache << " a good cache file\n";
  EXPECT_GE(part_written, 1) << "no kill landed in the middle of a write";
}

// Two processes saving the same cache at once, as two runs sharing a cache file do: each writes
// a temporary file of its own, so neither fails, and a reader meanwhile only ever finds a whole,
// good file under the cache's name.
TEST_F(Roadmap, ConcurrentWritersNeitherFailNorShowAPartialFile) {
  const uint64_t hash = smallSourceHash();
  const fs::path cache = fs::path(test::tempPath("concurrent")) / "roadmap.bin";
  std::vector<pid_t> writers;
  for (int w = 0; w < 2; ++w) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        for (int i = 0; i < 20; ++i) saveRoadmap(rm, hash, cache.string());
      } catch (...) {
        _exit(1);
      }
      _exit(0);
    }
    writers.push_back(child);
  }
  int reads = 0, failed_reads = 0;
  std::size_t running = writers.size();
  while (running > 0) {
    if (fs::exists(cache)) {
      LabeledRoadmap loaded;
      std::string why;
      ++reads;
      if (!loadRoadmap(cache.string(), hash, rm.dof, loaded, why)) {
        ++failed_reads;
        ADD_FAILURE() << "read while writing: " << why;
      }
    }
    for (pid_t& w : writers) {
      int status = 0;
      if (w > 0 && waitpid(w, &status, WNOHANG) == w) {
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
        w = -1;
        --running;
      }
    }
  }
  std::cout << "[concurrent writers] 2 x 20 saves, " << reads << " reads meanwhile, " << failed_reads << " failed\n";
  LabeledRoadmap loaded;
  std::string why;
  ASSERT_TRUE(loadRoadmap(cache.string(), hash, rm.dof, loaded, why)) << why;
  expectSameRoadmap(rm, loaded);
  EXPECT_TRUE(tempFilesOf(cache).empty());
}

// A write that fails part-way (here the file size limit, like a full disk) throws, removes its
// temporary file and leaves the cache that was there as it was.
TEST_F(Roadmap, FailedCacheWriteLeavesTheOldCacheAndNoTemporaryFile) {
  const uint64_t hash = smallSourceHash();
  const fs::path dir = test::tempPath("write_fails");
  const fs::path cache = dir / "roadmap.bin";
  saveRoadmap(rm, hash, cache.string());
  const std::vector<char> before = readBytes(cache.string());
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    signal(SIGXFSZ, SIG_IGN);  // write(2) then fails with EFBIG instead of killing the process
    const rlimit limit{4096, 4096};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      saveRoadmap(rm, hash ^ 1u, cache.string());
    } catch (const std::exception&) {
      _exit(0);
    }
    _exit(1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the write past the size limit did not throw";
  std::vector<fs::path> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path());
  EXPECT_EQ(left, std::vector<fs::path>{cache}) << "only the old cache may remain";
  EXPECT_TRUE(readBytes(cache.string()) == before);
}

// A cache folder that cannot be made (its parent is a regular file, which stops root as well):
// the planner is built from the roadmap it built in memory, warns once that it is not cached,
// and plans. One build of the tiny roadmap.
TEST_F(Roadmap, UnwritableCacheFolderStillPlans) {
  const Config& tiny = tinyConfig();
  const LabeledRoadmap& tiny_rm = tinyRoadmap();
  const uint64_t hash = sourceHash(tiny.roadmapInputs(), *test::robot());
  const std::string file = test::writeTemp("not_a_folder", "a regular file\n");
  const std::string cache = file + "/roadmap.bin";
  EXPECT_THROW(saveRoadmap(tiny_rm, hash, cache), std::exception);
  EXPECT_THROW(saveRoadmap(tiny_rm, hash, "/proc/shelf_rearrangement/roadmap.bin"), std::exception);

  std::string log;
  RearrangementPlanner planner(
      tiny, test::robot(), [&](const std::string& m) { log += m; }, cache);
  EXPECT_FALSE(planner.roadmapInfo().loaded_from_cache);
  expectSameRoadmap(tiny_rm, planner.roadmap());
  std::size_t warnings = 0;
  for (std::size_t at = log.find("not cached"); at != std::string::npos; at = log.find("not cached", at + 1))
    ++warnings;
  EXPECT_EQ(warnings, 1u) << log;
  EXPECT_TRUE(fs::is_regular_file(file));

  PlanRequest req;
  req.time_limit = 30;
  const PlanResult r = planner.plan(generateInstance(s, 4, 1), req);
  EXPECT_TRUE(r.solved()) << r.message;
}

// buildRoadmap promises the same roadmap for a scene whatever the thread count; its cells'
// grasps are generated by per-thread generators in whatever order the threads take the cells,
// so a cell's grasps must not depend on what the generator did before.
TEST(RoadmapDeterminism, CellGraspsDoNotDependOnTheGeneratorsHistory) {
  const Config& config = test::smallConfig();
  const Scene& s = config.scene;
  const unsigned seed = config.roadmap.seed;
  int differing = 0, compared = 0;
  for (int c : {s.grid.index(0, 3), s.grid.index(2, 10), s.grid.index(3, 15), s.grid.index(1, 18)}) {
    CollisionWorld fresh_world(s, test::robot(), config.ik), used_world(s, test::robot(), config.ik);
    GraspGenerator fresh(fresh_world, config.grasp, config.collision), used(used_world, config.grasp, config.collision);
    for (int other = 0; other < 6; ++other) used.generate(s.grid.center(s.grid.index(4, 2 * other + 1)), 99 + other);
    const PositionGrasps a = fresh.generate(s.grid.center(c), seed * 7919u + c);
    const PositionGrasps b = used.generate(s.grid.center(c), seed * 7919u + c);
    ++compared;
    bool same = a.grasps.size() == b.grasps.size();
    for (std::size_t i = 0; same && i < a.grasps.size(); ++i)
      same = a.grasps[i].q_grasp == b.grasps[i].q_grasp && a.grasps[i].q_pregrasp == b.grasps[i].q_pregrasp &&
             a.grasps[i].allCells() == b.grasps[i].allCells();
    if (!same) {
      ++differing;
      ADD_FAILURE() << "cell " << c << ": grasps differ after the generator was used for other cells ("
                    << a.grasps.size() << " vs " << b.grasps.size() << " grasps)";
    }
  }
  std::cout << "[determinism] cells compared " << compared << ", differing " << differing << "\n";
}

// Queries from configurations off the roadmap (the pre-grasps of objects at their starts) join
// it through straight motions whose sweep is kept per plan and read against each query's
// objects. Many queries from the same ends, among different objects, by one planner: every
// path, joins included, passes the exact check against all the objects, and each answer is the
// one a fresh planner (nothing kept) gives to the same query.
TEST_F(Roadmap, KeptJoinsAnswerLikeFreshOnes) {
  CollisionWorld world(s, test::robot(), c.ik);
  const Instance inst = generateInstance(s, 8, 5);
  std::vector<Eigen::Vector2d> starts;
  for (const ObjectSpec& o : inst.objects) starts.push_back(o.start);
  RoadmapPlanner kept(rm, world, c.roadmap_query, c.collision, test::heldObject());
  kept.setOffGridObjects(starts);
  GraspGenerator grasps(world, c.grasp, c.collision);
  std::vector<JointVector> ends;
  for (int k = 0; k < inst.size(); ++k)
    for (const Grasp& g : grasps.generate(starts[k], 31u + k).grasps) ends.push_back(g.q_pregrasp);
  ASSERT_GE(ends.size(), 4u);
  std::mt19937_64 rng(3);
  int found = 0, joins_checked = 0;
  for (int q = 0; q < 40; ++q) {
    Arrangement a = Arrangement::start(inst);
    for (int k = 0; k < inst.size(); ++k)
      if (rng() % 3 == 0) a.where[k] = static_cast<int16_t>(inst.objects[k].goal_cell);
    std::array<Eigen::Vector2d, kMaxObjects> xy;
    const SceneObjects objects = objectsOf(s, inst, a, -1, xy);
    const JointVector& from = ends[rng() % ends.size()];
    const JointVector to = q % 2 ? ends[rng() % ends.size()] : rm.nodeConfig(rm.home_node);
    const MotionMode mode = q % 4 == 1 ? MotionMode::Transfer : MotionMode::Transit;
    std::vector<JointVector> path, fresh_path;
    const bool ok = kept.query(from, to, objects, mode, Deadline::in(30), path);
    RoadmapPlanner fresh(rm, world, c.roadmap_query, c.collision, test::heldObject());
    fresh.setOffGridObjects(starts);
    EXPECT_EQ(ok, fresh.query(from, to, objects, mode, Deadline::in(30), fresh_path)) << "query " << q;
    found += ok;
    for (std::size_t i = 0; ok && i + 1 < path.size(); ++i) {
      EXPECT_TRUE(
          kept.segmentValid(path[i], path[i + 1], objects, mode == MotionMode::Transfer, RoadmapPlanner::Statics::All))
          << "query " << q << " piece " << i;
      joins_checked += i == 0 || i + 2 == path.size();
    }
  }
  std::cout << "[joins] queries found " << found << "/40, join motions checked " << joins_checked << "\n";
  EXPECT_GT(found, 5);
}
