#include "shelf_rearrangement/task/solution_io.h"

#include <fstream>
#include <iomanip>
#include <limits>

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {
namespace {

TrajectorySegment::Kind kindFrom(const YamlReader& r, const std::string& name) {
  for (auto k : TrajectorySegment::kKinds)
    if (name == kindName(k)) return k;
  r.fail("kind", "unknown segment kind '" + name + "'");
}

// `from` / `to`: the start (-1) or a cell, range-checked before the narrowing to int16_t.
int16_t whereFrom(const YamlReader& m, const std::string& name) {
  const int v = m.integer(name);
  if (v < Arrangement::kAtStart || v > std::numeric_limits<int16_t>::max())
    m.fail(name, "neither -1 (the start) nor a cell");
  return static_cast<int16_t>(v);
}

}  // namespace

void saveSolution(const Solution& solution, const std::string& method, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path, "", "cannot write file");
    out << std::setprecision(17);
    out << "method: " << method << "\nmotions:\n";
    for (const Motion& m : solution.motions) {
      out << "  - object: " << m.object << "\n    from: " << m.from << "\n    to: " << m.to << "\n    segments:\n";
      for (const TrajectorySegment& s : m.segments) {
        out << "      - kind: " << kindName(s.kind) << "\n        holding: " << (s.holding ? "true" : "false")
            << "\n        waypoints:\n";
        for (const JointVector& q : s.waypoints) {
          out << "          - [";
          for (int i = 0; i < q.size(); ++i) out << (i ? ", " : "") << q[i];
          out << "]\n";
        }
      }
    }
    if (!out) throw InputError(path, "", "write failed");
  }
  std::rename(tmp.c_str(), path.c_str());
}

Solution loadSolution(const std::string& path, const Instance& instance, int dof) {
  const YamlReader root = YamlReader::parseFile(path);
  root.textOr("method", "");  // which planner wrote the plan (saveSolution): a known key, not needed to replay it
  const YamlReader motions = root.child("motions");
  Solution s;
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const YamlReader m = motions.at(i);
    Motion motion;
    motion.object = m.integer("object");
    if (motion.object < 0 || motion.object >= instance.size()) m.fail("object", "not an object of the instance");
    motion.from = whereFrom(m, "from");
    motion.to = whereFrom(m, "to");
    const YamlReader segments = m.child("segments");
    if (segments.size() == 0) segments.fail("", "a motion needs segments");
    for (std::size_t j = 0; j < segments.size(); ++j) {
      const YamlReader sr = segments.at(j);
      TrajectorySegment seg;
      seg.kind = kindFrom(sr, sr.text("kind"));
      seg.holding = sr.flagOr("holding", false);
      const YamlReader wps = sr.child("waypoints");
      if (wps.size() == 0) wps.fail("", "a segment needs waypoints");
      for (std::size_t k = 0; k < wps.size(); ++k) {
        const std::vector<double> q = wps.at(k).asNumbers();
        if (static_cast<int>(q.size()) != dof) wps.at(k).fail("", "expected " + std::to_string(dof) + " joint values");
        seg.waypoints.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), dof));
      }
      motion.segments.push_back(std::move(seg));
    }
    s.motions.push_back(std::move(motion));
  }
  root.rejectUnknownKeys();
  return s;
}

}  // namespace shelf
