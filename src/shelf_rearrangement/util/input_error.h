#pragma once
#include <stdexcept>
#include <string>

namespace shelf {

// Raised for any bad user input (YAML, URDF, instance files). The message always names the file
// and the key or object at fault, so a command can print it as is and exit non-zero.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& key, const std::string& what)
      : std::runtime_error(file + ": " + (key.empty() ? std::string() : key + ": ") + what), file_(file), key_(key) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

}  // namespace shelf
