#pragma once
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "shelf_rearrangement/scene/cell_mask.h"

namespace shelf {

struct Box {
  std::string name;
  Eigen::Vector3d size;
  Eigen::Vector3d center;  // axis-aligned in the base frame
};

struct RobotSettings {
  std::string urdf_path;  // resolved (absolute or relative to the working folder)
  std::string base_link;
  std::string tool_link;
  std::vector<std::string> planning_joints;
  std::vector<double> home;
  std::vector<std::pair<std::string, std::string>> disabled_collision_pairs;
};

struct IkSettings {
  int restarts = 30;
  int max_iterations = 200;
  double position_tolerance = 5e-4;
  double orientation_tolerance = 5e-3;
};

struct GraspSettings {
  std::vector<double> approach_yaws;  // radians
  double below_top = 0.03;
  double pregrasp_distance = 0.05;
  double lift = 0.05;
  Eigen::Vector3d tool_up_axis = Eigen::Vector3d::UnitX();
};

struct RoadmapSettings {
  int nodes = 16000;
  double biased_fraction = 0.5;
  Eigen::Vector3d biased_region_min, biased_region_max;
  bool include_pregrasps = true;
  double k_scale = 3.5;
  double edge_step = 0.0349;  // radians, max-norm: edges checked and labelled at this step
  unsigned seed = 1;
  std::string cache_dir;  // with ~ expanded
};

struct MotionSettings {
  double check_step = 0.0087;  // radians, max-norm: every exact check of a motion
  int connect_neighbours = 20;
  int max_lazy_repairs = 30;
  int shortcut_iterations = 40;
  double velocity_scale = 0.5;
  // Trajectory timing (motion/time_parameterization): rad/s² per planning joint, not scaled by
  // velocity_scale, and the rate at which the timed trajectory is sampled.
  std::vector<double> max_joint_acceleration;
  double trajectory_rate = 50.0;  // Hz
  // Thorough moves (ManipulationPlanner::setThorough): a roadmap query that fails is asked
  // again of the sampling planner, with this many samples, at most this many times a move.
  long sampling_samples = 20000;
  int sampling_queries_per_move = 4;
};

struct PlannerSettings {
  std::string method = "CIRS";
  double time_limit = 180.0;
  int perts_max_perturbations = 0;  // 0: no cap
  double perts_improve_effort = 0.0;  // see PertsOptions::improve_effort (0: the first plan)
  long perts_model_move_budget = 0;   // see PertsOptions::model_move_budget (0: off)
  unsigned seed = 1;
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
  const Eigen::Vector2d& origin() const { return origin_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return rows_ * cols_; }
  double step() const { return step_; }
  int index(int row, int col) const { return row * cols_ + col; }
  int rowOf(int cell) const { return cell / cols_; }
  int colOf(int cell) const { return cell % cols_; }
  Eigen::Vector2d center(int cell) const {
    return origin_ + step_ * Eigen::Vector2d(rowOf(cell), colOf(cell));
  }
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

// Everything about the world that does not change during planning, loaded from shelf_scene.yaml.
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
  RobotSettings robot;
  IkSettings ik;
  double safety_margin = 0.002;
  GraspSettings grasp;
  RoadmapSettings roadmap;
  MotionSettings motion;
  PlannerSettings planner;
  double validator_step = 0.0087;

  double objectCenterZ() const { return surface_z + 0.5 * object_height; }
  double graspZ() const { return surface_z + object_height - grasp.below_top; }
  // True when an object of this scene standing at p lies inside the shelf's free interior.
  bool insideShelf(const Eigen::Vector2d& p) const;
  // Text that changes whenever anything a roadmap depends on changes (for the cache hash).
  std::string fingerprint() const;
};

// Loads and validates a scene file; throws InputError naming the file and key on bad input.
Scene loadScene(const std::string& path);

// The package's folder (config/, urdf/): $SHELF_REARRANGEMENT_DIR when set, else the share folder
// of the install prefix this library was loaded from, else the source folder it was built from.
// defaultScenePath() is its config/shelf_scene.yaml.
std::string defaultScenePath();
std::string packageDirectory();

}  // namespace shelf
