#include "shelf_rearrangement/scene/arrangement.h"

namespace shelf {

Arrangement Arrangement::start(const Instance& inst) {
  Arrangement a;
  a.count = inst.size();
  a.where.fill(kAtStart);
  return a;
}

Arrangement Arrangement::goal(const Instance& inst) {
  Arrangement a = start(inst);
  for (int k = 0; k < a.count; ++k) a.where[k] = static_cast<int16_t>(inst.objects[k].goal_cell);
  return a;
}

std::size_t Arrangement::hash() const {
  std::size_t h = 1469598103934665603ull;  // FNV-1a over the used entries
  for (int k = 0; k < count; ++k) {
    h ^= static_cast<uint16_t>(where[k]);
    h *= 1099511628211ull;
  }
  return h;
}

Eigen::Vector2d positionOf(const Scene& scene, const Instance& inst, const Arrangement& a, int k) {
  return a.where[k] == Arrangement::kAtStart ? inst.objects[k].start : scene.grid.center(a.where[k]);
}

int positionsExcept(const Scene& scene, const Instance& inst, const Arrangement& a, int except,
                    std::array<Eigen::Vector2d, kMaxObjects>& out) {
  int n = 0;
  for (int k = 0; k < a.count; ++k)
    if (k != except && a.where[k] != Arrangement::kAbsent) out[n++] = positionOf(scene, inst, a, k);
  return n;
}

CellMask occupiedCells(const Scene& scene, const Instance& inst, const Arrangement& a, int except) {
  CellMask m;
  for (int k = 0; k < a.count; ++k) {
    if (k == except || a.where[k] == Arrangement::kAbsent) continue;
    if (a.where[k] == Arrangement::kAtStart)
      m |= scene.grid.overlapping(inst.objects[k].start, scene.object_radius);
    else
      m.set(a.where[k]);
  }
  return m;
}

}  // namespace shelf
