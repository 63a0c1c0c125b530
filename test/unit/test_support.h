#pragma once
// Shared fixtures of the unit tests: the default config and robot, loaded once.
#include <string>

#include "shelf_rearrangement/robot/robot_model.h"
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

}  // namespace shelf::test
