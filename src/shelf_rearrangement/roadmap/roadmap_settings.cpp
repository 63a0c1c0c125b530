#include "shelf_rearrangement/roadmap/roadmap_settings.h"

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

RoadmapSettings readRoadmapSettings(const YamlReader& root) {
  const YamlReader r = root.child("roadmap");
  RoadmapSettings m;
  m.nodes = r.integer("nodes");
  if (m.nodes < 10) r.fail("nodes", "must be at least 10");
  m.biased_fraction = r.number("biased_fraction");
  if (m.biased_fraction < 0.0 || m.biased_fraction > 1.0) r.fail("biased_fraction", "must lie in [0, 1]");
  m.biased_region_min = r.vector3("biased_region_min");
  m.biased_region_max = r.vector3("biased_region_max");
  m.include_pregrasps = r.flagOr("include_pregrasps", m.include_pregrasps);
  m.k_scale = r.number("k_scale");
  r.requirePositive("k_scale", m.k_scale);
  m.edge_step = r.number("edge_step_deg") * kDegToRad;
  r.requirePositive("edge_step_deg", m.edge_step);
  m.seed = static_cast<unsigned>(r.integer("seed"));
  m.cache_dir = r.textOr("cache_dir", m.cache_dir);
  return m;
}

RoadmapQuerySettings readRoadmapQuerySettings(const YamlReader& root) {
  const YamlReader m = root.child("motion");
  RoadmapQuerySettings s;
  s.connect_neighbours = m.integer("connect_neighbours");
  s.max_lazy_repairs = m.integer("max_lazy_repairs");
  if (s.connect_neighbours <= 0) m.fail("connect_neighbours", "must be positive");
  return s;
}

}  // namespace shelf
