#include "shelf_rearrangement/scene/instance.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <set>

#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {
namespace {

constexpr double kGoalTolerance = 1e-3;

std::string objectKey(std::size_t index, int id) {
  return "objects[" + std::to_string(index) + "] (id " + std::to_string(id) + ")";
}

}  // namespace

void validateInstance(const Instance& inst, const Scene& scene) {
  // An Arrangement holds at most kMaxObjects: the planners would write past its end.
  if (inst.objects.size() > static_cast<std::size_t>(kMaxObjects))
    throw InputError(inst.source, "objects",
                     std::to_string(inst.objects.size()) + " objects, more than the " + std::to_string(kMaxObjects) +
                         " a plan supports");
  const double min_gap = 2.0 * scene.object_radius - 1e-9;
  std::set<int> ids;
  for (std::size_t i = 0; i < inst.objects.size(); ++i) {
    const ObjectSpec& o = inst.objects[i];
    const std::string key = objectKey(i, o.id);
    if (!ids.insert(o.id).second) throw InputError(inst.source, key, "duplicate id");
    if (!scene.insideShelf(o.start)) throw InputError(inst.source, key + ".start", "outside the shelf");
    if (!scene.insideShelf(o.goal)) throw InputError(inst.source, key + ".goal", "outside the shelf");
    if (scene.grid.cellAt(o.goal, kGoalTolerance) < 0)
      throw InputError(inst.source, key + ".goal", "not within 1 mm of a grid cell centre");
    for (std::size_t j = 0; j < i; ++j) {
      const ObjectSpec& p = inst.objects[j];
      if ((o.start - p.start).norm() < min_gap)
        throw InputError(inst.source, key + ".start", "overlaps object id " + std::to_string(p.id));
      if ((o.goal - p.goal).norm() < min_gap)
        throw InputError(inst.source, key + ".goal", "overlaps object id " + std::to_string(p.id));
    }
  }
}

Instance loadInstance(const std::string& path, const Scene& scene) {
  const YamlReader root = YamlReader::parseFile(path);
  const YamlReader objects = root.child("objects");
  Instance inst;
  inst.source = path;
  if (objects.size() == 0) objects.fail("", "no objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const YamlReader o = objects.at(i);
    ObjectSpec spec;
    spec.id = o.integer("id");
    const auto s = o.fixedNumbers<2>("start");
    const auto g = o.fixedNumbers<2>("goal");
    spec.start = {s[0], s[1]};
    spec.goal = {g[0], g[1]};
    spec.goal_cell = scene.grid.cellAt(spec.goal, kGoalTolerance);
    inst.objects.push_back(spec);
  }
  root.rejectUnknownKeys();
  validateInstance(inst, scene);
  return inst;
}

void saveInstance(const Instance& inst, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write file");
  out << std::fixed << std::setprecision(4);
  out << "# " << inst.source << "\nobjects:\n";
  for (const ObjectSpec& o : inst.objects)
    out << "  - {id: " << o.id << ", start: [" << o.start.x() << ", " << o.start.y() << "], goal: [" << o.goal.x()
        << ", " << o.goal.y() << "]}\n";
  if (!out) throw InputError(path, "", "write failed");
}

Instance generateInstance(const Scene& scene, int count, unsigned seed) {
  const std::string source = "generated(" + std::to_string(count) + ", " + std::to_string(seed) + ")";
  if (count <= 0 || count > static_cast<int>(scene.goal_cells.size()))
    throw InputError(source, "objects", "object count must lie in 1.." + std::to_string(scene.goal_cells.size()));
  const StartSampling& r = scene.sampling;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(r.x_min, r.x_max), uy(r.y_min, r.y_max);
  auto rounded = [&](double v) { return std::round(v / r.rounding) * r.rounding; };
  for (int draw = 0; draw < r.max_redraws; ++draw) {
    Instance inst;
    inst.source = source;
    bool failed = false;
    for (int k = 0; k < count && !failed; ++k) {
      bool placed = false;
      for (int t = 0; t < r.tries_per_object && !placed; ++t) {
        const Eigen::Vector2d p(rounded(ux(rng)), rounded(uy(rng)));
        if (!scene.insideShelf(p)) continue;
        bool clear = true;
        for (const ObjectSpec& o : inst.objects) clear = clear && (o.start - p).norm() >= r.min_separation;
        if (!clear) continue;
        ObjectSpec spec;
        spec.id = k;
        spec.start = p;
        spec.goal_cell = scene.goal_cells[k];
        spec.goal = scene.grid.center(spec.goal_cell);
        inst.objects.push_back(spec);
        placed = true;
      }
      failed = !placed;
    }
    if (!failed) return inst;
  }
  throw InputError(source, "start_sampling", "could not place the objects; the sampling box is too small");
}

}  // namespace shelf
