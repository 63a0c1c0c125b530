#include "shelf_rearrangement/scene/scene.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>

#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/util/file_paths.h"
#include "shelf_rearrangement/util/yaml_reader.h"

#ifndef SHELF_REARRANGEMENT_SOURCE_DIR
#define SHELF_REARRANGEMENT_SOURCE_DIR "."
#endif

namespace shelf {
namespace {

void readShelf(const YamlReader& root, Scene& s) {
  const YamlReader shelf = root.child("shelf");
  const YamlReader obstacles = shelf.child("obstacles");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const YamlReader o = obstacles.at(i);
    Box b{o.text("name"), o.vector3("size"), o.vector3("center")};
    if (!(b.size.array() > 0.0).all()) o.fail("size", "every side must be positive");
    s.obstacles.push_back(b);
  }
  s.surface_z = shelf.number("surface_z");
  s.interior_min = shelf.vector3("interior_min");
  s.interior_max = shelf.vector3("interior_max");
  if (!(s.interior_min.array() < s.interior_max.array()).all())
    shelf.fail("interior_max", "must exceed interior_min in x, y and z");
}

void readGrid(const YamlReader& root, Scene& s) {
  const YamlReader g = root.child("grid");
  const auto origin = g.fixedNumbers<2>("origin");
  const double step = g.number("step");
  g.requirePositive("step", step);
  const int rows = g.integer("rows"), cols = g.integer("cols");
  if (rows <= 0) g.fail("rows", "must be positive");
  if (cols <= 0) g.fail("cols", "must be positive");
  if (static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) > kMaxCells)
    g.fail("rows", "rows * cols exceeds the " + std::to_string(kMaxCells) + " cells supported");
  s.grid = CellGrid(Eigen::Vector2d(origin[0], origin[1]), step, rows, cols);
  for (int c = 0; c < s.grid.size(); ++c)
    if (!s.insideShelf(s.grid.center(c))) g.fail("", "cell " + std::to_string(c) + " lies outside the shelf interior");

  const YamlReader goals = root.child("goals").child("goal_cells");
  // One goal per object, and an arrangement holds at most kMaxObjects.
  if (goals.size() > static_cast<std::size_t>(kMaxObjects))
    goals.fail("", std::to_string(goals.size()) + " goals, more than the " + std::to_string(kMaxObjects) +
                       " objects an instance holds");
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
  s.sampling = StartSampling{x[0],
                             x[1],
                             y[0],
                             y[1],
                             r.number("rounding"),
                             r.number("min_separation"),
                             r.integer("tries_per_object"),
                             r.integerOr("max_redraws", StartSampling().max_redraws)};
  r.requirePositive("rounding", s.sampling.rounding);
  if (s.sampling.tries_per_object <= 0) r.fail("tries_per_object", "must be positive");
  if (!s.insideShelf({x[0], y[0]}) || !s.insideShelf({x[1], y[1]}))
    r.fail("x_range", "the sampling box must lie inside the shelf interior");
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

bool Scene::isSupport(const Box& b) const { return std::abs(b.center.z() + b.size.z() / 2 - surface_z) < 1e-9; }

bool Scene::overSupport(const Eigen::Vector2d& xy) const {
  for (const Box& b : obstacles)
    if (isSupport(b) && ((xy - b.center.head<2>()).cwiseAbs() - b.size.head<2>() / 2).maxCoeff() <= 0.0) return true;
  return false;
}

Scene Scene::movedBy(const Eigen::Vector3d& offset) const {
  Scene moved = *this;
  for (Box& b : moved.obstacles) b.center += offset;
  moved.surface_z += offset.z();
  moved.interior_min += offset;
  moved.interior_max += offset;
  moved.grid = grid.movedBy(offset.head<2>());
  moved.sampling.x_min += offset.x();
  moved.sampling.x_max += offset.x();
  moved.sampling.y_min += offset.y();
  moved.sampling.y_max += offset.y();
  return moved;
}

Scene readScene(const YamlReader& root) {
  Scene s;
  s.source_file = root.file();
  readShelf(root, s);
  const YamlReader objects = root.child("objects");
  s.object_radius = objects.number("radius");
  s.object_height = objects.number("height");
  objects.requirePositive("radius", s.object_radius);
  objects.requirePositive("height", s.object_height);
  readGrid(root, s);
  readSampling(root, s);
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
