#include "shelf_rearrangement/util/file_paths.h"

#include <cstdlib>

namespace shelf {

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string resolveRelative(const std::string& base_file, const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  return folderOf(base_file) + "/" + path;
}

std::string expandHome(const std::string& path) {
  if (path.size() >= 1 && path[0] == '~') {
    const char* home = std::getenv("HOME");
    return std::string(home ? home : ".") + path.substr(1);
  }
  return path;
}

}  // namespace shelf
