// The config reader (loadConfig: scene and settings) on arbitrary bytes: a config is accepted, or
// refused with an InputError naming the file.
#include "fuzz_support.h"

using namespace shelf;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = fuzz::writeInput(data, size, "scene.yaml");
  try {
    loadConfig(path);
  } catch (const InputError& e) {
    fuzz::requireNamesFile(e, path, data, size);
  }
  return 0;
}
