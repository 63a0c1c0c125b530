#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>

#include "shelf_rearrangement/scene/instance.h"

namespace shelf {

constexpr int kMaxObjects = 16;

// Where every object of an instance is: at its (off-grid) start position, or on a grid cell
// (its goal or a buffer). A small value type: the search trees copy, compare and hash it.
struct Arrangement {
  static constexpr int16_t kAtStart = -1;
  // Not in the scene at all: only for asking the motion layer what a move would need without
  // that object (GraspModelSearch's conflict sets); no plan holds it.
  static constexpr int16_t kAbsent = -2;
  int count = 0;
  std::array<int16_t, kMaxObjects> where{};

  static Arrangement start(const Instance& inst);
  static Arrangement goal(const Instance& inst);
  bool operator==(const Arrangement& o) const { return count == o.count && where == o.where; }
  bool operator!=(const Arrangement& o) const { return !(*this == o); }
  std::size_t hash() const;
};

struct ArrangementHash {
  std::size_t operator()(const Arrangement& a) const { return a.hash(); }
};

// Exact position of object k in arrangement a.
Eigen::Vector2d positionOf(const Scene& scene, const Instance& inst, const Arrangement& a, int k);
// Positions of all objects except `except` (-1: none) and the absent ones, written to out;
// returns the count.
int positionsExcept(const Scene& scene, const Instance& inst, const Arrangement& a, int except,
                    std::array<Eigen::Vector2d, kMaxObjects>& out);
// Grid cells occupied by the objects except `except` (and the absent): a cell object occupies its cell, an
// off-grid one every cell its footprint overlaps.
CellMask occupiedCells(const Scene& scene, const Instance& inst, const Arrangement& a, int except = -1);

}  // namespace shelf
