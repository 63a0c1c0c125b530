#pragma once
#include <bitset>
#include <cstddef>

namespace shelf {

// Capacity of a cell set. The paper's grid has 147 cells; three 64-bit words hold them, so
// label tests in the A* inner loop are three ANDs. A grid with more cells is rejected at load.
constexpr std::size_t kMaxCells = 192;
using CellMask = std::bitset<kMaxCells>;

inline bool intersects(const CellMask& a, const CellMask& b) { return (a & b).any(); }

}  // namespace shelf
