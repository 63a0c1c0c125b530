#include "shelf_rearrangement/scene/scene.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "shelf_rearrangement/util/yaml_reader.h"

#ifndef SHELF_REARRANGEMENT_SOURCE_DIR
#define SHELF_REARRANGEMENT_SOURCE_DIR "."
#endif

namespace shelf {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string resolveRelative(const std::string& base_file, const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  return folderOf(base_file) + "/" + path;
}

std::string expandHome(const std::string& path) {
  if (path.size() >= 1 && path[0] == '~') {
    const char* home = std::getenv("HOME");
    return std::string(home ? home : ".") + path.substr(1);
  }
  return path;
}

Eigen::Vector3d vec3(const YamlReader& r, const std::string& key) {
  const auto v = r.fixedNumbers<3>(key);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

void requirePositive(const YamlReader& r, const std::string& key, double v) {
  if (!(v > 0.0)) r.fail(key, "must be positive");
}

void readShelf(const YamlReader& root, Scene& s) {
  const YamlReader shelf = root.child("shelf");
  const YamlReader obstacles = shelf.child("obstacles");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const YamlReader o = obstacles.at(i);
    Box b{o.text("name"), vec3(o, "size"), vec3(o, "center")};
    if (!(b.size.array() > 0.0).all()) o.fail("size", "every side must be positive");
    s.obstacles.push_back(b);
  }
  s.surface_z = shelf.number("surface_z");
  s.interior_min = vec3(shelf, "interior_min");
  s.interior_max = vec3(shelf, "interior_max");
  if (!(s.interior_min.array() < s.interior_max.array()).all())
    shelf.fail("interior_max", "must exceed interior_min in x, y and z");
}

void readGrid(const YamlReader& root, Scene& s) {
  const YamlReader g = root.child("grid");
  const auto origin = g.fixedNumbers<2>("origin");
  const double step = g.number("step");
  requirePositive(g, "step", step);
  const int rows = g.integer("rows"), cols = g.integer("cols");
  if (rows <= 0) g.fail("rows", "must be positive");
  if (cols <= 0) g.fail("cols", "must be positive");
  if (static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) > kMaxCells)
    g.fail("rows", "rows * cols exceeds the " + std::to_string(kMaxCells) + " cells supported");
  s.grid = CellGrid(Eigen::Vector2d(origin[0], origin[1]), step, rows, cols);
  for (int c = 0; c < s.grid.size(); ++c)
    if (!s.insideShelf(s.grid.center(c)))
      g.fail("", "cell " + std::to_string(c) + " lies outside the shelf interior");

  const YamlReader goals = root.child("goals").child("goal_cells");
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const YamlReader e = goals.at(i);
    const std::vector<double> rc = e.asNumbers();
    if (rc.size() != 2) e.fail("", "expected [row, col]");
    // Checked as doubles: converting one outside int's range to int is undefined.
    if (!(rc[0] >= 0 && rc[0] < rows && rc[1] >= 0 && rc[1] < cols) || std::floor(rc[0]) != rc[0] ||
        std::floor(rc[1]) != rc[1])
      e.fail("", "not a cell of the grid");
    const int cell = s.grid.index(static_cast<int>(rc[0]), static_cast<int>(rc[1]));
    for (int prev : s.goal_cells)
      if (prev == cell) e.fail("", "cell used twice");
    s.goal_cells.push_back(cell);
  }
}

void readSampling(const YamlReader& root, Scene& s) {
  const YamlReader r = root.child("start_sampling");
  const auto x = r.fixedNumbers<2>("x_range");
  const auto y = r.fixedNumbers<2>("y_range");
  if (!(x[0] < x[1])) r.fail("x_range", "must be increasing");
  if (!(y[0] < y[1])) r.fail("y_range", "must be increasing");
  s.sampling = StartSampling{x[0], x[1], y[0], y[1], r.number("rounding"),
                             r.number("min_separation"), r.integer("tries_per_object"),
                             r.integerOr("max_redraws", 10000)};
  requirePositive(r, "rounding", s.sampling.rounding);
  if (s.sampling.tries_per_object <= 0) r.fail("tries_per_object", "must be positive");
  if (!s.insideShelf({x[0], y[0]}) || !s.insideShelf({x[1], y[1]}))
    r.fail("x_range", "the sampling box must lie inside the shelf interior");
}

void readRobot(const YamlReader& root, Scene& s) {
  const YamlReader r = root.child("robot");
  s.robot.urdf_path = resolveRelative(s.source_file, r.text("urdf"));
  s.robot.base_link = r.text("base_link");
  s.robot.tool_link = r.text("tool_link");
  s.robot.planning_joints = r.texts("planning_joints");
  if (s.robot.planning_joints.empty()) r.fail("planning_joints", "must not be empty");
  s.robot.home = r.numbers("home", s.robot.planning_joints.size());
  if (r.has("disabled_collision_pairs")) {
    const YamlReader pairs = r.child("disabled_collision_pairs");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const YamlReader p = pairs.at(i);
      if (p.size() != 2) p.fail("", "expected [link_a, link_b]");
      const std::vector<std::string> names = p.asTexts();
      s.robot.disabled_collision_pairs.emplace_back(names[0], names[1]);
    }
  }
  const YamlReader ik = root.child("ik");
  s.ik.restarts = ik.integer("restarts");
  s.ik.max_iterations = ik.integer("max_iterations");
  s.ik.position_tolerance = ik.number("position_tolerance");
  s.ik.orientation_tolerance = ik.number("orientation_tolerance");
  if (s.ik.restarts < 0) ik.fail("restarts", "must not be negative");
  if (s.ik.max_iterations <= 0) ik.fail("max_iterations", "must be positive");
}

void readGrasp(const YamlReader& root, Scene& s) {
  const YamlReader g = root.child("grasp");
  for (double deg : g.numbers("approach_yaws_deg")) s.grasp.approach_yaws.push_back(deg * kDegToRad);
  if (s.grasp.approach_yaws.empty()) g.fail("approach_yaws_deg", "must not be empty");
  s.grasp.below_top = g.number("below_top");
  s.grasp.pregrasp_distance = g.number("pregrasp_distance");
  s.grasp.lift = g.number("lift");
  s.grasp.tool_up_axis = vec3(g, "tool_up_axis");
  if (s.grasp.tool_up_axis.norm() < 1e-9) g.fail("tool_up_axis", "must not be zero");
  s.grasp.tool_up_axis.normalize();
  requirePositive(g, "pregrasp_distance", s.grasp.pregrasp_distance);
  if (!(s.grasp.below_top >= 0.0 && s.grasp.below_top < s.object_height))
    g.fail("below_top", "must lie within the object's height");
}

void readRoadmap(const YamlReader& root, Scene& s) {
  const YamlReader r = root.child("roadmap");
  RoadmapSettings& m = s.roadmap;
  m.nodes = r.integer("nodes");
  if (m.nodes < 10) r.fail("nodes", "must be at least 10");
  m.biased_fraction = r.number("biased_fraction");
  if (m.biased_fraction < 0.0 || m.biased_fraction > 1.0) r.fail("biased_fraction", "must lie in [0, 1]");
  m.biased_region_min = vec3(r, "biased_region_min");
  m.biased_region_max = vec3(r, "biased_region_max");
  m.include_pregrasps = r.flagOr("include_pregrasps", true);
  m.k_scale = r.number("k_scale");
  requirePositive(r, "k_scale", m.k_scale);
  m.edge_step = r.number("edge_step_deg") * kDegToRad;
  requirePositive(r, "edge_step_deg", m.edge_step);
  m.seed = static_cast<unsigned>(r.integer("seed"));
  m.cache_dir = expandHome(r.textOr("cache_dir", "~/.ros/shelf_rearrangement"));
}

void readPlanning(const YamlReader& root, Scene& s) {
  const YamlReader m = root.child("motion");
  s.motion.check_step = m.number("check_step_deg") * kDegToRad;
  requirePositive(m, "check_step_deg", s.motion.check_step);
  s.motion.connect_neighbours = m.integer("connect_neighbours");
  s.motion.max_lazy_repairs = m.integer("max_lazy_repairs");
  s.motion.shortcut_iterations = m.integer("shortcut_iterations");
  s.motion.velocity_scale = m.number("velocity_scale");
  s.motion.sampling_samples = m.integer("sampling_samples");
  s.motion.sampling_queries_per_move = m.integer("sampling_queries_per_move");
  if (s.motion.sampling_samples < 0) m.fail("sampling_samples", "must be 0 (off) or positive");
  if (s.motion.sampling_queries_per_move < 0) m.fail("sampling_queries_per_move", "must be 0 (off) or positive");
  if (s.motion.connect_neighbours <= 0) m.fail("connect_neighbours", "must be positive");
  if (!(s.motion.velocity_scale > 0.0 && s.motion.velocity_scale <= 1.0))
    m.fail("velocity_scale", "must lie in (0, 1]");
  // One value for every joint, or one per planning joint.
  const std::size_t dof = s.robot.planning_joints.size();
  s.motion.max_joint_acceleration = m.child("max_joint_acceleration").isSequence()
                                        ? m.numbers("max_joint_acceleration", dof)
                                        : std::vector<double>(dof, m.number("max_joint_acceleration"));
  for (double a : s.motion.max_joint_acceleration)
    if (!(a > 0.0)) m.fail("max_joint_acceleration", "must be positive (rad/s^2)");
  s.motion.trajectory_rate = m.number("trajectory_rate");
  requirePositive(m, "trajectory_rate", s.motion.trajectory_rate);

  const YamlReader p = root.child("planner");
  s.planner.method = p.text("method");
  s.planner.time_limit = p.number("time_limit");
  requirePositive(p, "time_limit", s.planner.time_limit);
  s.planner.perts_max_perturbations = p.integer("perts_max_perturbations");
  if (s.planner.perts_max_perturbations < 0) p.fail("perts_max_perturbations", "must be 0 (no cap) or positive");
  s.planner.perts_improve_effort = p.number("perts_improve_effort");
  if (!(s.planner.perts_improve_effort >= 0.0)) p.fail("perts_improve_effort", "must be 0 or positive");
  s.planner.perts_model_move_budget = p.integer("perts_model_move_budget");
  if (s.planner.perts_model_move_budget < 0) p.fail("perts_model_move_budget", "must be 0 or positive");
  s.planner.seed = static_cast<unsigned>(p.integer("seed"));

  const YamlReader v = root.child("validator");
  s.validator_step = v.number("step_deg") * kDegToRad;
  requirePositive(v, "step_deg", s.validator_step);

  const YamlReader c = root.child("collision");
  s.safety_margin = c.number("safety_margin");
  if (s.safety_margin < 0.0) c.fail("safety_margin", "must not be negative");
}

}  // namespace

int CellGrid::cellAt(const Eigen::Vector2d& p, double tolerance) const {
  const Eigen::Vector2d rc = (p - origin_) / step_;
  const int row = static_cast<int>(std::lround(rc.x())), col = static_cast<int>(std::lround(rc.y()));
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) return -1;
  const int cell = index(row, col);
  return (center(cell) - p).norm() <= tolerance ? cell : -1;
}

CellMask CellGrid::overlapping(const Eigen::Vector2d& p, double r) const {
  CellMask mask;
  for (int cell = 0; cell < size(); ++cell)
    if ((center(cell) - p).norm() < 2.0 * r - 1e-9) mask.set(cell);  // touching is not overlapping
  return mask;
}

bool Scene::insideShelf(const Eigen::Vector2d& p) const {
  const double r = object_radius;
  return p.x() - r >= interior_min.x() - 1e-9 && p.x() + r <= interior_max.x() + 1e-9 &&
         p.y() - r >= interior_min.y() - 1e-9 && p.y() + r <= interior_max.y() + 1e-9;
}

std::string Scene::fingerprint() const {
  std::ostringstream out;
  out << std::setprecision(17);
  for (const Box& b : obstacles) out << b.name << b.size.transpose() << b.center.transpose() << ';';
  out << surface_z << object_radius << object_height << grid.rows() << grid.cols() << grid.step()
      << grid.center(0).transpose() << ';';
  for (const auto& j : robot.planning_joints) out << j << ',';
  out << robot.base_link << robot.tool_link << ';';
  for (const auto& p : robot.disabled_collision_pairs) out << p.first << '-' << p.second << ',';
  for (double y : grasp.approach_yaws) out << y << ',';
  out << grasp.below_top << grasp.pregrasp_distance << grasp.tool_up_axis.transpose() << ';';
  out << ik.restarts << ik.max_iterations << ik.position_tolerance << ik.orientation_tolerance;
  out << roadmap.nodes << roadmap.biased_fraction << roadmap.biased_region_min.transpose()
      << roadmap.biased_region_max.transpose() << roadmap.include_pregrasps << roadmap.k_scale
      << roadmap.edge_step << motion.check_step << roadmap.seed << safety_margin << ';';
  // The URDF's text itself, so an edited robot invalidates every cache built from it.
  std::ifstream urdf(robot.urdf_path);
  out << urdf.rdbuf();
  return out.str();
}

Scene loadScene(const std::string& path) {
  const YamlReader root = YamlReader::parseFile(path);
  Scene s;
  s.source_file = path;
  readShelf(root, s);
  const YamlReader objects = root.child("objects");
  s.object_radius = objects.number("radius");
  s.object_height = objects.number("height");
  requirePositive(objects, "radius", s.object_radius);
  requirePositive(objects, "height", s.object_height);
  readGrid(root, s);
  readSampling(root, s);
  readRobot(root, s);
  readGrasp(root, s);
  readRoadmap(root, s);
  readPlanning(root, s);
  root.rejectUnknownKeys();
  return s;
}

namespace {

// PREFIX/share/shelf_rearrangement when this library was installed as PREFIX/lib/lib*.so and
// the install holds the scene; empty otherwise (the devel space keeps no share copy of config/).
std::string installedShareDirectory() {
  Dl_info info;
  if (!dladdr(reinterpret_cast<void*>(&installedShareDirectory), &info) || !info.dli_fname) return "";
  const std::string lib_dir = folderOf(info.dli_fname);
  const std::string share = folderOf(lib_dir) + "/share/shelf_rearrangement";
  return access((share + "/config/shelf_scene.yaml").c_str(), R_OK) == 0 ? share : "";
}

}  // namespace

std::string packageDirectory() {
  if (const char* dir = std::getenv("SHELF_REARRANGEMENT_DIR")) return dir;
  static const std::string installed = installedShareDirectory();
  return installed.empty() ? SHELF_REARRANGEMENT_SOURCE_DIR : installed;
}

std::string defaultScenePath() { return packageDirectory() + "/config/shelf_scene.yaml"; }

}  // namespace shelf
