// The plan reader (loadSolution) on arbitrary bytes, for a 3-object instance of the default
// scene: a plan is accepted with every motion usable, or refused with an InputError naming the file.
#include "fuzz_support.h"
#include "shelf_rearrangement/task/solution_io.h"

using namespace shelf;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const Scene& scene = fuzz::defaultConfig().scene;
  static const Instance instance = generateInstance(scene, 3, 1);
  const int dof = static_cast<int>(fuzz::defaultConfig().robot.planning_joints.size());
  const std::string path = fuzz::writeInput(data, size, "plan.yaml");
  try {
    const Solution s = loadSolution(path, instance, dof);
    // The validator and the playback read each motion's ends.
    for (const Motion& m : s.motions)
      if (m.start().size() != dof || m.end().size() != dof) std::abort();
  } catch (const InputError& e) {
    fuzz::requireNamesFile(e, path, data, size);
  }
  return 0;
}
