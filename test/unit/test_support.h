#pragma once
// Shared fixtures of the unit tests: the default scene and robot, loaded once.
#include <string>

#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf::test {

const Scene& scene();
std::shared_ptr<const RobotModel> robot();
// A fresh path in a per-run temporary folder.
std::string tempPath(const std::string& name);
// Writes `text` to a temporary file and returns its path.
std::string writeTemp(const std::string& name, const std::string& text);
// The default scene file's text with `from` replaced by `to` (exactly once), as a new file.
std::string sceneVariant(const std::string& name, const std::string& from, const std::string& to);

}  // namespace shelf::test
