#pragma once
#include <string>

namespace shelf {

// The folder part of a file path ("." when there is none).
std::string folderOf(const std::string& path);
// `path` itself when empty or absolute, otherwise taken relative to the folder of `base_file`
// (how a config file names the files beside it).
std::string resolveRelative(const std::string& base_file, const std::string& path);
// A leading ~ replaced by $HOME (by "." when HOME is unset).
std::string expandHome(const std::string& path);

}  // namespace shelf
