#include "test_support.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace shelf::test {

const Config& config() {
  static const Config c = loadConfig(defaultScenePath());
  return c;
}

const Scene& scene() { return config().scene; }

std::shared_ptr<const RobotModel> robot() {
  static const std::shared_ptr<const RobotModel> r = RobotModel::load(config().robot);
  return r;
}

HeldObject heldObject() { return standardHeldObject(config().scene, config().grasp); }

std::string tempPath(const std::string& name) {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("shelf_unit_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir + "/" + name;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  std::ofstream(path) << text;
  return path;
}

std::string sceneVariant(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(defaultScenePath());
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  const auto at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
    throw std::logic_error("sceneVariant: '" + from + "' must occur exactly once");
  text.replace(at, from.size(), to);
  // Keep relative paths (the URDF) working from the temporary folder.
  const std::string pkg = packageDirectory();
  const auto urdf = text.find("urdf: ../urdf/");
  if (urdf != std::string::npos) text.replace(urdf, 14, "urdf: " + pkg + "/urdf/");
  return writeTemp(name, text);
}

ObjectSpec objectSpec(const Scene& scene, int id, const Eigen::Vector2d& start, int goal_cell) {
  ObjectSpec o;
  o.id = id;
  o.start = start;
  o.goal_cell = goal_cell;
  o.goal = scene.grid.center(goal_cell);
  return o;
}

}  // namespace shelf::test

// The unit tests' entry point (catkin_add_gtest links gtest without gtest_main). Weak, so a
// test file that brings its own main() takes precedence without a link error.
__attribute__((weak)) int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
