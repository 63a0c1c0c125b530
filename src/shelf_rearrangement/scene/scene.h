#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "shelf_rearrangement/scene/cell_mask.h"

namespace shelf {

class YamlReader;

struct Box {
  std::string name;
  Eigen::Vector3d size;
  Eigen::Vector3d center;  // axis-aligned in the base frame
};

struct StartSampling {
  double x_min, x_max, y_min, y_max;
  double rounding = 0.001;
  double min_separation = 0.12;
  int tries_per_object = 20;
  int max_redraws = 10000;
};

// The candidate grid P_T: rows along x, columns along y, index = row * cols + col.
class CellGrid {
 public:
  CellGrid() = default;
  CellGrid(Eigen::Vector2d origin, double step, int rows, int cols)
      : origin_(origin), step_(step), rows_(rows), cols_(cols) {}
  CellGrid movedBy(const Eigen::Vector2d& offset) const { return CellGrid(origin_ + offset, step_, rows_, cols_); }
  const Eigen::Vector2d& origin() const { return origin_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return rows_ * cols_; }
  double step() const { return step_; }
  int index(int row, int col) const { return row * cols_ + col; }
  int rowOf(int cell) const { return cell / cols_; }
  int colOf(int cell) const { return cell % cols_; }
  Eigen::Vector2d center(int cell) const { return origin_ + step_ * Eigen::Vector2d(rowOf(cell), colOf(cell)); }
  // The cell whose centre lies within `tolerance` of p, or -1.
  int cellAt(const Eigen::Vector2d& p, double tolerance) const;
  // Every cell whose disc of radius r overlaps a disc of radius r centred at p: the cells an
  // off-grid object occupies for label purposes.
  CellMask overlapping(const Eigen::Vector2d& p, double r) const;

 private:
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double step_ = 0.06;
  int rows_ = 0, cols_ = 0;
};

// The world that does not change during planning: shelf, objects, candidate grid, goals and how
// start positions are drawn (sections shelf, objects, grid, goals and start_sampling of the
// config file; the rest of the file is the layers' settings, see task/config.h).
struct Scene {
  std::string source_file;
  std::vector<Box> obstacles;
  double surface_z = 0.0;
  Eigen::Vector3d interior_min, interior_max;
  double object_radius = 0.03;
  double object_height = 0.25;
  CellGrid grid;
  std::vector<int> goal_cells;  // per object id
  StartSampling sampling;

  double objectCenterZ() const { return surface_z + 0.5 * object_height; }
  // The same shelf, objects' places and goals moved by `offset` in the base frame (a shelf whose
  // pose was measured): every position of the scene, none of its sizes.
  Scene movedBy(const Eigen::Vector3d& offset) const;
  // True when an object of this scene standing at p lies inside the shelf's free interior.
  bool insideShelf(const Eigen::Vector2d& p) const;
  // Whether the objects stand on box b: its top is the surface.
  bool isSupport(const Box& b) const;
  // Whether xy lies above a support box (outside the shelf, a held object may go lower than the
  // surface).
  bool overSupport(const Eigen::Vector2d& xy) const;
};

// Reads and checks the scene's sections of a config file; throws InputError naming the file and
// key on bad input. Unknown keys are the whole file's reader's to reject (loadConfig).
Scene readScene(const YamlReader& root);

// The package's folder (config/, urdf/): $SHELF_REARRANGEMENT_DIR when set, else the share folder
// of the install prefix this library was loaded from, else the source folder it was built from.
// defaultScenePath() is its config/shelf_scene.yaml.
std::string defaultScenePath();
std::string packageDirectory();

}  // namespace shelf
