#include "plan_markers.h"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "plan_messages.h"

namespace shelf_ros {

std::vector<PlannedMove> plannedMoves(const shelf::Solution& solution, const shelf::Instance& instance,
                                      const shelf::Scene& scene) {
  std::vector<PlannedMove> moves;
  for (const shelf::Motion& m : solution.motions) {
    if (m.object < 0 || m.object >= instance.size() || m.to < 0 || m.to >= scene.grid.size()) continue;
    const shelf::ObjectSpec& o = instance.objects[m.object];
    const auto cellName = [&o](int cell) {
      return std::string(cell == o.goal_cell ? "goal c" : "buffer c") + std::to_string(cell);
    };
    PlannedMove move;
    move.object_id = o.id;
    const bool from_start = m.from < 0 || m.from >= scene.grid.size();  // Arrangement::kAtStart
    move.from = from_start ? o.start : scene.grid.center(m.from);
    move.from_name = from_start ? "start" : cellName(m.from);
    move.to = scene.grid.center(m.to);
    move.to_name = cellName(m.to);
    move.to_buffer = m.to != o.goal_cell;
    moves.push_back(std::move(move));
  }
  return moves;
}

std::string planStatusText(const shelf::PlanResult& result, const std::string& method, double execution_seconds) {
  std::vector<int> cells = result.buffer_cells;
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  std::string buffers;
  for (int cell : cells) buffers += (buffers.empty() ? "buffers c" : ", c") + std::to_string(cell);
  char execution[64];
  std::snprintf(execution, sizeof execution, "; executes in %.1f s", execution_seconds);
  // Two lines: the whole text stays within the view above the shelf.
  return planSummary(result, method) + " planning\n" + (buffers.empty() ? "no buffers" : buffers) + execution;
}

}  // namespace shelf_ros
