// The instance reader (loadInstance) on arbitrary bytes: an instance is accepted and usable, or
// refused with an InputError naming the file.
#include "fuzz_support.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/scene/instance.h"

using namespace shelf;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const Scene& scene = fuzz::defaultConfig().scene;
  const std::string path = fuzz::writeInput(data, size, "instance.yaml");
  try {
    const Instance inst = loadInstance(path, scene);
    // What every planner does first with an accepted instance.
    occupiedCells(scene, inst, Arrangement::goal(inst));
  } catch (const InputError& e) {
    fuzz::requireNamesFile(e, path, data, size);
  }
  return 0;
}
