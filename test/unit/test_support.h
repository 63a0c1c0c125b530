#pragma once
// Shared fixtures of the unit tests: the default config and robot, loaded once.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/task/config.h"

namespace shelf::test {

const Config& config();
const Scene& scene();  // config().scene
std::shared_ptr<const RobotModel> robot();
// The object in hand as the default grasp rule holds it.
HeldObject heldObject();
// A fresh path in a per-run temporary folder.
std::string tempPath(const std::string& name);
// Writes `text` to a temporary file and returns its path.
std::string writeTemp(const std::string& name, const std::string& text);
// The default scene file's text with `from` replaced by `to` (exactly once), as a new file.
std::string sceneVariant(const std::string& name, const std::string& from, const std::string& to);

// An object starting at `start` whose goal is the centre of `goal_cell`.
ObjectSpec objectSpec(const Scene& scene, int id, const Eigen::Vector2d& start, int goal_cell);

// Two sequences of the same length whose elements `same` finds equal (by its expectations), each
// traced with its index.
template <class T, class Same>
void expectEachSame(const std::vector<T>& a, const std::vector<T>& b, Same same) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("element " + std::to_string(i));
    same(a[i], b[i]);
  }
}

}  // namespace shelf::test
