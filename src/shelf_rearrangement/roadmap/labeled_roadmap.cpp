#include "shelf_rearrangement/roadmap/labeled_roadmap.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>
#include <thread>

#include "shelf_rearrangement/roadmap/nearest_neighbors.h"
#include "shelf_rearrangement/util/file_paths.h"
#include "shelf_rearrangement/util/interpolation.h"
#include "shelf_rearrangement/util/parallel.h"

// xxHash compiled into this file (header-only use of the library): the payload's checksum.
#define XXH_INLINE_ALL
#include <xxhash.h>

namespace shelf {
namespace {

constexpr char kMagic[8] = {'S', 'H', 'R', 'M', 'A', 'P', '\0', '\1'};
// 3: the payload's checksum is XXH3-64.
constexpr uint32_t kFormatVersion = 3;
constexpr int kSampleAttempts = 200;

uint64_t fnv1a(const void* data, std::size_t n, uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::mt19937_64 rngFor(unsigned seed, uint64_t stream, uint64_t index) {
  std::seed_seq seq{static_cast<uint64_t>(seed), stream, index};
  return std::mt19937_64(seq);
}

// Samples one node: with the tool in the shelf above the objects (biased) or uniform in the
// joint limits; valid against robot and shelf. False when no valid sample was found.
bool sampleNode(const RoadmapInputs& s, CollisionWorld& world, GraspGenerator& grasps, bool biased,
                std::mt19937_64& rng, JointVector& q) {
  const RobotModel& robot = world.kinematics().robot();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < kSampleAttempts; ++attempt) {
    if (biased) {
      const Eigen::Vector3d p =
          s.roadmap.biased_region_min + (s.roadmap.biased_region_max - s.roadmap.biased_region_min)
                                            .cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      const double yaw = s.grasp.approach_yaws[rng() % s.grasp.approach_yaws.size()];
      Eigen::Isometry3d target = grasps.toolTarget(p.head<2>(), yaw, 0.0);
      target.translation() = p;
      if (!world.kinematics().solve(target, uniformConfiguration(robot, rng), rng, q, 0)) continue;
    } else {
      q = uniformConfiguration(robot, rng);
    }
    world.setConfiguration(q);
    if (world.robotValid(s.collision.safety_margin)) return true;
  }
  return false;
}

struct EdgeLabel {
  bool valid = false;
  bool holdable = true;
  CellMask transit, transfer;
};

// Per-thread state of the edge labelling.
struct EdgeLabeler {
  EdgeLabeler(const RoadmapInputs& in, CollisionWorld& w)
      : world(w),
        swept(w.scene()),
        held(standardHeldObject(in.scene, in.grasp)),
        reach(w.reachBound(held)),
        edge_step(in.roadmap.edge_step),
        margin(in.collision.safety_margin),
        max_tilt(in.collision.max_held_tilt) {}
  CollisionWorld& world;
  SweptCellLabeler swept;
  HeldObject held;
  double reach, edge_step, margin, max_tilt;
  std::vector<BoxCorners> robot_prev, robot_now;
  BoxCorners held_prev, held_now;

  // Checks the edge against robot and shelf at the edge step and labels the whole sweep between
  // consecutive waypoints (SweptCellLabeler), so the labels hold at any finer step.
  EdgeLabel label(const JointVector& a, const JointVector& b) {
    EdgeLabel out;
    const int n = interpolationSegments(a, b, edge_step);
    const double dq = (b - a).cwiseAbs().sum() / n;
    const double deviation = reach * dq * dq / 8.0;
    CellMask held_cells;
    for (int i = 0; i <= n; ++i) {
      world.setConfiguration(a + (b - a) * (static_cast<double>(i) / n), &held);
      if (!world.robotValid(margin)) return out;
      if (out.holdable && !world.heldValid(margin, max_tilt)) out.holdable = false;
      world.boxCorners(robot_now, held_now);
      if (i > 0) {
        for (std::size_t k = 0; k < robot_now.size(); ++k)
          swept.add(robot_prev[k], robot_now[k], margin, deviation, out.transit);
        swept.add(held_prev, held_now, margin, deviation, held_cells);
      }
      std::swap(robot_prev, robot_now);
      std::swap(held_prev, held_now);
    }
    out.transfer = out.transit | held_cells;
    out.valid = true;
    return out;
  }
};

// Sizes a new vector to n elements, asking the kernel to back a large one with huge pages before
// anything touches it: faulting the roadmap's ~200 MB of arrays in 4 KB at a time was most of a
// load. A hint only, refused where huge pages are off.
template <class T>
void resizeOnHugePages(std::vector<T>& v, std::size_t n) {
  constexpr std::size_t kWorthIt = std::size_t{4} << 20;
  if (v.empty() && n * sizeof(T) >= kWorthIt) {
    v.reserve(n);
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t first = (begin + page - 1) & ~(page - 1);
    const std::uintptr_t last = (begin + n * sizeof(T)) & ~(page - 1);
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
  v.resize(n);
}

// --- binary cache ---

// A mask is stored as its 64-bit words, lowest cells first.
constexpr std::size_t kMaskWords = kMaxCells / 64;
static_assert(kMaxCells % 64 == 0, "masks are stored as whole words");
const CellMask kLowWord(~0ull);

// The two ends of the payload's field list (payloadFields): the writer appends each field given,
// the reader fills each field from the bytes, throwing on anything short or out of bounds.
class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    buf_.insert(buf_.end(), p, p + sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<uint64_t>(v.size());
    const auto* p = reinterpret_cast<const char*>(v.data());
    buf_.insert(buf_.end(), p, p + v.size() * sizeof(T));
  }
  void mask(const CellMask& m) {
    for (std::size_t w = 0; w < kMaskWords; ++w) pod(((m >> (64 * w)) & kLowWord).to_ullong());
  }
  void joints(const JointVector& q) {
    pod<uint32_t>(q.size());
    for (int i = 0; i < q.size(); ++i) pod(q[i]);
  }
  void text(const std::string& s) {
    pod<uint64_t>(s.size());
    buf_.insert(buf_.end(), s.begin(), s.end());
  }
  void dof(int dof) { pod<int32_t>(dof); }
  // The length of a list written element by element (the bound is the reader's to check).
  uint64_t count(std::size_t n, uint64_t = 0, const char* = nullptr) {
    pod<uint64_t>(n);
    return n;
  }
  template <class T>
  void resize(const std::vector<T>&, std::size_t) {}
  template <class T>
  const T& element(const std::vector<T>& v, std::size_t i) {
    return v[i];
  }
  const std::vector<char>& data() const { return buf_; }

 private:
  std::vector<char> buf_;
};

class Reader {
 public:
  // `dof`: the robot's, which the payload must name.
  Reader(const char* p, std::size_t n, int dof) : p_(p), end_(p + n), dof_(dof) {}
  template <class T>
  void pod(T& v) {
    need(sizeof(T));
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
  }
  template <class T>
  void vec(std::vector<T>& v) {
    const uint64_t n = read<uint64_t>();
    if (n > static_cast<uint64_t>(end_ - p_) / sizeof(T)) throw std::runtime_error("truncated");
    resizeOnHugePages(v, n);
    // An empty vector's data() may be null, which memcpy must not get even for 0 bytes.
    if (n > 0) std::memcpy(reinterpret_cast<char*>(v.data()), p_, n * sizeof(T));
    p_ += n * sizeof(T);
  }
  // Whole words, highest first (bit by bit, the masks would be most of a load).
  void mask(CellMask& m) {
    need(kMaskWords * sizeof(uint64_t));
    uint64_t words[kMaskWords];
    std::memcpy(words, p_, sizeof words);
    p_ += sizeof words;
    m.reset();
    for (std::size_t w = kMaskWords; w-- > 0;) {
      m <<= 64;
      m |= CellMask(words[w]);
    }
  }
  void joints(JointVector& q) {
    const uint32_t n = read<uint32_t>();
    if (n > kMaxDof) throw std::runtime_error("bad joint vector");
    q.resize(n);
    for (uint32_t i = 0; i < n; ++i) q[i] = read<double>();
  }
  void text(std::string& s) {
    const uint64_t n = read<uint64_t>();
    need(n);
    s.assign(p_, p_ + n);
    p_ += n;
  }
  void dof(int& dof) {
    dof = read<int32_t>();
    if (dof != dof_) throw std::runtime_error("dof mismatch");
  }
  // A list's length, refused (`too_many`) above `limit` when one is given.
  uint64_t count(std::size_t, uint64_t limit = 0, const char* too_many = nullptr) {
    const uint64_t n = read<uint64_t>();
    if (too_many && n > limit) throw std::runtime_error(too_many);
    return n;
  }
  template <class T>
  void resize(std::vector<T>& v, std::size_t n) {
    resizeOnHugePages(v, n);
  }
  // Grown one element at a time: a damaged count runs out of bytes before it runs out of memory.
  template <class T>
  T& element(std::vector<T>& v, std::size_t) {
    return v.emplace_back();
  }
  bool atEnd() const { return p_ == end_; }

 private:
  template <class T>
  T read() {
    T v;
    pod(v);
    return v;
  }
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(end_ - p_) < n) throw std::runtime_error("truncated");
  }
  const char* p_;
  const char* end_;
  int dof_;
};

// The payload's fields in file order, written (Io = Writer, a const roadmap) or read (Io =
// Reader) by the same list, so that the two cannot drift apart.
template <class Io, class Roadmap>
void payloadFields(Io& io, Roadmap& rm) {
  static_assert(sizeof(int) == sizeof(int32_t), "ints are stored as 32 bits");
  io.dof(rm.dof);
  io.vec(rm.configs);
  io.vec(rm.offsets);
  io.vec(rm.targets);
  io.vec(rm.edge_of);
  io.vec(rm.edge_length);
  io.vec(rm.holdable);
  io.vec(rm.edges);
  io.resize(rm.transit, rm.edges.size());
  io.resize(rm.transfer, rm.edges.size());
  for (std::size_t e = 0; e < rm.edges.size(); ++e) {
    io.mask(rm.transit[e]);
    io.mask(rm.transfer[e]);
  }
  io.pod(rm.home_node);
  const uint64_t cells = io.count(rm.cell_grasps.size(), kMaxCells, "more cells than a grid holds");
  io.resize(rm.cell_grasps, cells);
  io.resize(rm.pregrasp_node, cells);
  for (uint64_t c = 0; c < cells; ++c) {
    auto& p = rm.cell_grasps[c];
    io.pod(p.xy.x());
    io.pod(p.xy.y());
    io.pod(p.cell);
    io.mask(p.footprint);
    io.text(p.failure);
    const uint64_t count = io.count(p.grasps.size());
    for (uint64_t i = 0; i < count; ++i) {
      auto& g = io.element(p.grasps, i);
      io.pod(g.yaw);
      io.joints(g.q_grasp);
      io.joints(g.q_lifted);
      io.joints(g.q_pregrasp);
      io.mask(g.grasp_cells);
      io.mask(g.pregrasp_cells);
      io.mask(g.approach_cells);
      io.mask(g.holding_cells);
    }
    io.vec(rm.pregrasp_node[c]);
  }
}

// write(2) may write fewer bytes than asked.
void writeAll(int fd, const char* p, std::size_t n, const std::string& path) {
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) throw std::runtime_error("writing roadmap cache " + path + " failed: " + std::strerror(errno));
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

// Removes the temporary cache file unless it was renamed into place, so a failed write leaves
// nothing behind.
struct TempFile {
  std::string path;
  int fd = -1;
  bool committed = false;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!committed) ::unlink(path.c_str());
  }
};

}  // namespace

std::string roadmapFingerprint(const RoadmapInputs& in, const RobotModel& robot) {
  const Scene& scene = in.scene;
  const RoadmapSettings& roadmap = in.roadmap;
  std::ostringstream out;
  out << std::setprecision(17);
  for (const Box& b : scene.obstacles) out << b.name << b.size.transpose() << b.center.transpose() << ';';
  out << scene.surface_z << scene.object_radius << scene.object_height << scene.grid.rows() << scene.grid.cols()
      << scene.grid.step() << scene.grid.center(0).transpose() << ';';
  // The planning joints, base and tool link (the chain's ends) and the link pairs left unchecked.
  for (const auto& j : robot.jointNames()) out << j << ',';
  out << robot.links().front().name << robot.links().back().name << ';';
  for (const auto& p : robot.disabledCollisionPairs()) out << p.first << '-' << p.second << ',';
  for (double y : in.grasp.approach_yaws) out << y << ',';
  out << in.grasp.below_top << in.grasp.pregrasp_distance << in.grasp.lift_height << in.grasp.tool_up_axis.transpose()
      << in.grasp.postures << ';';
  out << in.ik.restarts << in.ik.max_iterations << in.ik.position_tolerance << in.ik.orientation_tolerance;
  out << roadmap.nodes << roadmap.biased_fraction << roadmap.biased_region_min.transpose()
      << roadmap.biased_region_max.transpose() << roadmap.include_pregrasps << roadmap.k_scale << roadmap.edge_step
      << in.collision.check_step << roadmap.seed << in.collision.safety_margin << in.collision.max_held_tilt << ';';
  // The URDF's text itself, so an edited robot invalidates every cache built from it.
  std::ifstream urdf(robot.urdfPath());
  out << urdf.rdbuf();
  return out.str();
}

uint64_t sourceHash(const RoadmapInputs& inputs, const RobotModel& robot) {
  const std::string f = roadmapFingerprint(inputs, robot);
  return fnv1a(f.data(), f.size());
}

std::string defaultCachePath(const RoadmapInputs& inputs, const RobotModel& robot) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(sourceHash(inputs, robot)));
  return expandHome(inputs.roadmap.cache_dir) + "/roadmap_" + hash + ".bin";
}

namespace {

// The node pairs to try as edges among the n nodes of rm.configs: each node with its k nearest
// (OMPL's GNAT), k = k_scale * e * (1 + 1/d) * ln n; sorted, each pair once.
std::vector<std::pair<int, int>> candidateEdges(const LabeledRoadmap& rm, int n, double k_scale) {
  const int k = std::min(
      n - 1, static_cast<int>(std::floor(k_scale * M_E * (1.0 + 1.0 / rm.dof) * std::log(static_cast<double>(n)))));
  ompl::NearestNeighborsGNATNoThreadSafety<int> nn;
  nn.setDistanceFunction([&](const int& a, const int& b) { return (rm.node(a) - rm.node(b)).norm(); });
  std::vector<int> all(n);
  for (int v = 0; v < n; ++v) all[v] = v;
  nn.add(all);
  std::vector<std::pair<int, int>> candidates;
  std::vector<int> near;
  for (int v = 0; v < n; ++v) {
    nn.nearestK(v, k + 1, near);
    for (int u : near)
      if (u != v) candidates.emplace_back(std::min(u, v), std::max(u, v));
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  return candidates;
}

// The valid candidate edges between `nodes` with their labels, and the CSR adjacency over them.
void addEdges(const std::vector<JointVector>& nodes, const std::vector<std::pair<int, int>>& candidates,
              const std::vector<EdgeLabel>& labels, LabeledRoadmap& rm) {
  const int n = static_cast<int>(nodes.size());
  std::vector<int> degree(n, 0);
  for (std::size_t e = 0; e < candidates.size(); ++e) {
    if (!labels[e].valid) continue;
    rm.edges.push_back(candidates[e]);
    rm.transit.push_back(labels[e].transit);
    rm.transfer.push_back(labels[e].transfer);
    rm.holdable.push_back(labels[e].holdable);
    rm.edge_length.push_back(static_cast<float>((nodes[candidates[e].first] - nodes[candidates[e].second]).norm()));
    ++degree[candidates[e].first];
    ++degree[candidates[e].second];
  }
  rm.offsets.assign(n + 1, 0);
  for (int v = 0; v < n; ++v) rm.offsets[v + 1] = rm.offsets[v] + degree[v];
  rm.targets.resize(rm.offsets[n]);
  rm.edge_of.resize(rm.offsets[n]);
  std::vector<int> fill(rm.offsets.begin(), rm.offsets.end() - 1);
  for (int e = 0; e < rm.edgeCount(); ++e) {
    const auto [a, b] = rm.edges[e];
    rm.targets[fill[a]] = b;
    rm.edge_of[fill[a]++] = e;
    rm.targets[fill[b]] = a;
    rm.edge_of[fill[b]++] = e;
  }
}

}  // namespace

LabeledRoadmap buildRoadmap(const RoadmapInputs& in, std::shared_ptr<const RobotModel> robot, int threads,
                            const Progress::Sink& progress) {
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const Scene& scene = in.scene;
  std::vector<std::unique_ptr<CollisionWorld>> worlds;
  std::vector<std::unique_ptr<GraspGenerator>> generators;
  for (int t = 0; t < threads; ++t) {
    worlds.push_back(std::make_unique<CollisionWorld>(scene, robot, in.ik));
    generators.push_back(std::make_unique<GraspGenerator>(*worlds.back(), in.grasp, in.collision));
  }
  LabeledRoadmap rm;
  rm.dof = robot->dof();
  const unsigned seed = in.roadmap.seed;

  // 1. Grasps of every cell.
  rm.cell_grasps.resize(scene.grid.size());
  {
    Progress bar("grasps", scene.grid.size(), progress);
    parallelFor(scene.grid.size(), threads, [&](int t, int c) {
      rm.cell_grasps[c] = generators[t]->generate(scene.grid.center(c), seed * 7919u + c);
      bar.tick();
    });
    bar.finish();
  }

  // 2. Nodes: home, pre-grasps, biased and uniform samples.
  std::vector<JointVector> nodes{robot->home()};
  rm.pregrasp_node.resize(scene.grid.size());
  for (int c = 0; c < scene.grid.size(); ++c)
    for (const Grasp& g : rm.cell_grasps[c].grasps) {
      rm.pregrasp_node[c].push_back(in.roadmap.include_pregrasps ? static_cast<int>(nodes.size()) : -1);
      if (in.roadmap.include_pregrasps) nodes.push_back(g.q_pregrasp);
    }
  const int samples = in.roadmap.nodes;
  const int biased = static_cast<int>(std::lround(samples * in.roadmap.biased_fraction));
  std::vector<JointVector> sampled(samples);
  std::vector<uint8_t> ok(samples, 0);
  {
    Progress bar("nodes", samples, progress);
    parallelFor(samples, threads, [&](int t, int i) {
      std::mt19937_64 rng = rngFor(seed, 1, i);
      ok[i] = sampleNode(in, *worlds[t], *generators[t], i < biased, rng, sampled[i]);
      bar.tick();
    });
    bar.finish();
  }
  for (int i = 0; i < samples; ++i)
    if (ok[i]) nodes.push_back(sampled[i]);
  const int n = static_cast<int>(nodes.size());
  rm.configs.resize(static_cast<std::size_t>(n) * rm.dof);
  for (int v = 0; v < n; ++v)
    for (int j = 0; j < rm.dof; ++j) rm.configs[static_cast<std::size_t>(v) * rm.dof + j] = nodes[v][j];

  // 3. Candidate edges to the nearest neighbours.
  const std::vector<std::pair<int, int>> candidates = candidateEdges(rm, n, in.roadmap.k_scale);

  // 4. Check and label every edge.
  std::vector<EdgeLabeler> labelers;
  for (auto& w : worlds) labelers.emplace_back(in, *w);
  std::vector<EdgeLabel> labels(candidates.size());
  {
    Progress bar("edges", static_cast<long>(candidates.size()), progress);
    parallelFor(static_cast<int>(candidates.size()), threads, [&](int t, int e) {
      labels[e] = labelers[t].label(nodes[candidates[e].first], nodes[candidates[e].second]);
      bar.tick();
    });
    bar.finish();
  }

  // 5. CSR adjacency of the valid edges.
  addEdges(nodes, candidates, labels, rm);
  rm.home_node = 0;
  rm.indexHalfEdges();
  return rm;
}

void LabeledRoadmap::indexHalfEdges() {
  resizeOnHugePages(half_transit, edge_of.size());
  resizeOnHugePages(half_transfer, edge_of.size());
  for (std::size_t h = 0; h < edge_of.size(); ++h) {
    half_transit[h] = transit[static_cast<std::size_t>(edge_of[h])];
    half_transfer[h] = transfer[static_cast<std::size_t>(edge_of[h])];
  }
}

void saveRoadmap(const LabeledRoadmap& rm, uint64_t source_hash, const std::string& path) {
  Writer w;
  payloadFields(w, rm);
  const std::vector<char>& payload = w.data();
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  // A name of its own per writer (pid + random), in the cache's folder so that rename() is
  // atomic: concurrent writers never share a file and a reader sees a whole file or none.
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".tmp.%ld.%08x", static_cast<long>(::getpid()), std::random_device()());
  const std::string tmp_path = path + suffix;
  const int fd = ::open(tmp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write roadmap cache " + tmp_path + ": " + std::strerror(errno));
  TempFile tmp{tmp_path, fd};
  std::vector<char> header(kMagic, kMagic + sizeof kMagic);
  const auto put = [&header](const auto& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    header.insert(header.end(), p, p + sizeof v);
  };
  put(kFormatVersion);
  put(source_hash);
  put(static_cast<uint64_t>(payload.size()));
  put(static_cast<uint64_t>(XXH3_64bits(payload.data(), payload.size())));
  writeAll(tmp.fd, header.data(), header.size(), tmp.path);
  writeAll(tmp.fd, payload.data(), payload.size(), tmp.path);
  // On disk before it gets the cache's name: after a crash the name holds a whole file or none.
  if (::fsync(tmp.fd) != 0)
    throw std::runtime_error("writing roadmap cache " + tmp.path + " failed: " + std::strerror(errno));
  const int written = tmp.fd;
  tmp.fd = -1;
  if (::close(written) != 0)
    throw std::runtime_error("writing roadmap cache " + tmp.path + " failed: " + std::strerror(errno));
  if (::rename(tmp.path.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp.path + " to " + path + ": " + std::strerror(errno));
  tmp.committed = true;
}

namespace {

// The header checked against the bytes after it, or false with the reason; `payload` and `size`
// then name the payload inside `data`.
bool checkHeader(const char* data, std::size_t n, const std::string& path, uint64_t source_hash, const char*& payload,
                 std::size_t& size, std::string& why) {
  uint32_t version = 0;
  uint64_t hash = 0, stored_size = 0, checksum = 0;
  constexpr std::size_t header = sizeof kMagic + sizeof version + sizeof hash + sizeof stored_size + sizeof checksum;
  if (n < header || std::memcmp(data, kMagic, sizeof kMagic) != 0) {
    why = path + " is not a roadmap cache";
    return false;
  }
  const char* p = data + sizeof kMagic;
  for (auto [field, bytes] : {std::pair<void*, std::size_t>{&version, sizeof version},
                              {&hash, sizeof hash},
                              {&stored_size, sizeof stored_size},
                              {&checksum, sizeof checksum}}) {
    std::memcpy(field, p, bytes);
    p += bytes;
  }
  if (version != kFormatVersion) {
    why = path + " has format version " + std::to_string(version) + ", expected " + std::to_string(kFormatVersion);
    return false;
  }
  if (hash != source_hash) {
    why = path + " was built from another scene, robot or parameters (stale)";
    return false;
  }
  if (stored_size != n - header) {
    why = path + " is truncated or has trailing bytes";
    return false;
  }
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION  // so that a fuzzer's mutations reach the parser below
  if (XXH3_64bits(p, n - header) != checksum) {
    why = path + " is damaged (checksum mismatch)";
    return false;
  }
#endif
  payload = p;
  size = n - header;
  return true;
}

// A file mapped read-only for as long as it lives: the reader copies its fields straight from
// the page cache instead of reading the whole file into a buffer first. Writers replace a cache
// by rename(), never in place, so the mapped file cannot shrink under the reader.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      missing_ = errno == ENOENT;
      error_ = std::strerror(errno);
      return;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
      error_ = std::strerror(errno);
    } else if (st.st_size > 0) {
      void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
      if (p == MAP_FAILED) {
        error_ = std::strerror(errno);
      } else {
        data_ = static_cast<const char*>(p);
        size_ = static_cast<std::size_t>(st.st_size);
        ::madvise(p, size_, MADV_SEQUENTIAL | MADV_WILLNEED);
      }
    }
    ::close(fd);
  }
  ~MappedFile() {
    if (data_) ::munmap(const_cast<char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  bool opened() const { return error_.empty(); }
  bool missing() const { return missing_; }
  const std::string& error() const { return error_; }
  const char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool missing_ = false;
  std::string error_;
};

// Every index the search and the planners follow without a check; throws on the first missing.
void checkIndices(const LabeledRoadmap& rm, int dof, bool read_to_end) {
  const int n = rm.nodeCount();
  const std::size_t edges = rm.edges.size();
  if (!read_to_end || n <= 0 || rm.configs.size() != static_cast<std::size_t>(n) * dof || rm.offsets.front() != 0 ||
      rm.offsets.back() != static_cast<int>(rm.targets.size()) || rm.targets.size() != rm.edge_of.size() ||
      rm.edge_length.size() != edges || rm.holdable.size() != edges)
    throw std::runtime_error("inconsistent sizes");
  if (!std::is_sorted(rm.offsets.begin(), rm.offsets.end())) throw std::runtime_error("decreasing offsets");
  const auto missing = [n](int v) { return v < 0 || v >= n; };
  if (std::any_of(rm.targets.begin(), rm.targets.end(), missing) ||
      std::any_of(rm.edges.begin(), rm.edges.end(),
                  [&](const auto& e) { return missing(e.first) || missing(e.second); }))
    throw std::runtime_error("edge to a missing node");
  if (missing(rm.home_node)) throw std::runtime_error("home node missing");
  for (int e : rm.edge_of)
    if (e < 0 || e >= rm.edgeCount()) throw std::runtime_error("half-edge of a missing edge");
  for (std::size_t c = 0; c < rm.cell_grasps.size(); ++c) {
    const std::vector<int>& nodes = rm.pregrasp_node[c];
    if (nodes.size() != rm.cell_grasps[c].grasps.size() || std::any_of(nodes.begin(), nodes.end(), missing))
      throw std::runtime_error("pre-grasp of a missing node");
    for (const Grasp& g : rm.cell_grasps[c].grasps)
      if (g.q_grasp.size() != dof || g.q_lifted.size() != dof || g.q_pregrasp.size() != dof)
        throw std::runtime_error("grasp of another dof");
  }
}

}  // namespace

bool loadRoadmap(const char* data, std::size_t size, const std::string& path, uint64_t source_hash, int dof,
                 LabeledRoadmap& out, std::string& why) {
  const char* payload = nullptr;
  std::size_t payload_size = 0;
  if (!checkHeader(data, size, path, source_hash, payload, payload_size, why)) return false;
  try {
    Reader r(payload, payload_size, dof);
    LabeledRoadmap rm;
    payloadFields(r, rm);
    checkIndices(rm, dof, r.atEnd());
    rm.indexHalfEdges();
    out = std::move(rm);
    return true;
  } catch (const std::exception& e) {
    why = path + " is damaged (" + e.what() + ")";
    return false;
  }
}

bool loadRoadmap(const std::string& path, uint64_t source_hash, int dof, LabeledRoadmap& out, std::string& why) {
  const MappedFile file(path);
  if (!file.opened()) {
    why = file.missing() ? "no cache file at " + path : "cannot read " + path + ": " + file.error();
    return false;
  }
  return loadRoadmap(file.data(), file.size(), path, source_hash, dof, out, why);
}

LabeledRoadmap loadOrBuildRoadmap(const RoadmapInputs& inputs, std::shared_ptr<const RobotModel> robot,
                                  const std::string& cache_path, bool force_rebuild, int threads,
                                  const Progress::Sink& progress, RoadmapBuildInfo& info) {
  const auto t0 = std::chrono::steady_clock::now();
  const uint64_t hash = sourceHash(inputs, *robot);
  info.cache_path = cache_path;
  LabeledRoadmap rm;
  if (!force_rebuild && loadRoadmap(cache_path, hash, robot->dof(), rm, info.cache_note)) {
    info.loaded_from_cache = true;
  } else {
    if (force_rebuild) info.cache_note = "rebuild requested";
    if (progress) progress("warning: building the roadmap: " + info.cache_note + "\n");
    rm = buildRoadmap(inputs, robot, threads, progress);
    try {
      saveRoadmap(rm, hash, cache_path);
    } catch (const std::exception& e) {
      if (progress) progress(std::string("warning: roadmap not cached (kept in memory only): ") + e.what() + "\n");
    }
  }
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rm;
}

}  // namespace shelf
