#pragma once
// Shared by the libFuzzer harnesses. The YAML readers take a path, so each input is written to
// a file of this process in /dev/shm (memory, no disk traffic) before it is read.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "shelf_rearrangement/task/config.h"
#include "shelf_rearrangement/util/input_error.h"

namespace shelf::fuzz {

inline std::string writeInput(const uint8_t* data, std::size_t size, const std::string& name) {
  static const std::string path = [&] {
    std::string p = "/dev/shm/shelf_fuzz_" + std::to_string(getpid()) + "_" + name;
    static std::string removed_at_exit = p;
    std::atexit([] { std::remove(removed_at_exit.c_str()); });
    return p;
  }();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), size);
  return path;
}

// Bad input must be refused with an InputError that names the file the bad key was written in:
// the input itself, or an existing file it reaches through `extends` (whose own errors name it).
inline void requireNamesFile(const InputError& e, const std::string& path, const uint8_t* data, std::size_t size) {
  const bool names_its_file = std::string(e.what()).rfind(e.file(), 0) == 0;
  const bool extends = std::string(reinterpret_cast<const char*>(data), size).find("extends") != std::string::npos;
  std::error_code error;
  const bool a_base = extends && std::filesystem::is_regular_file(e.file(), error);
  if (names_its_file && (e.file() == path || a_base)) return;
  std::fprintf(stderr, "InputError does not name %s: %s\n", path.c_str(), e.what());
  std::abort();
}

inline const Config& defaultConfig() {
  static const Config config = loadConfig(defaultScenePath());
  return config;
}

}  // namespace shelf::fuzz
