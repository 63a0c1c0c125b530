#pragma once
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <array>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "shelf_rearrangement/util/input_error.h"

namespace shelf {

// A YAML node that remembers which file and which key path it came from, so that every lookup
// failure becomes an InputError naming both ("scene.yaml: grid.step: expected a number").
// Every reader of one file records the keys looked up in each mapping (has, child and the
// value getters), so that rejectUnknownKeys() can name a key no lookup asked for: a typo of an
// optional key would otherwise fall back to its default unnoticed.
//
// A file may start from another: `extends: base.yaml` (relative to the file) reads the base
// first and lays the file's own keys over it, mapping by mapping; a sequence or a value replaces
// the base's whole. Every key keeps the file it was written in: errors name that file, and
// relative paths in it are taken from its folder (fileOf).
class YamlReader {
 public:
  static YamlReader parseFile(const std::string& path);

  bool has(const std::string& name) const;
  YamlReader child(const std::string& name) const;  // required
  YamlReader at(std::size_t index) const;
  std::size_t size() const;  // of a sequence; error if not a sequence
  bool isSequence() const { return node_.IsSequence(); }

  double number(const std::string& name) const;
  double numberOr(const std::string& name, double fallback) const;
  int integer(const std::string& name) const;
  int integerOr(const std::string& name, int fallback) const;
  bool flagOr(const std::string& name, bool fallback) const;
  std::string text(const std::string& name) const;
  std::string textOr(const std::string& name, const std::string& fallback) const;
  std::vector<double> numbers(const std::string& name) const;  // a sequence of numbers
  std::vector<double> numbers(const std::string& name, std::size_t expected_size) const;
  std::vector<std::string> texts(const std::string& name) const;
  template <std::size_t N>
  std::array<double, N> fixedNumbers(const std::string& name) const {
    const std::vector<double> v = numbers(name, N);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
    return out;
  }
  Eigen::Vector3d vector3(const std::string& name) const;  // [x, y, z]

  // Reads this node itself as a number / a sequence of numbers.
  double asNumber() const;
  std::vector<double> asNumbers() const;
  std::vector<std::string> asTexts() const;

  // After everything has been read: fails naming the first key, under this node, of a mapping
  // that no lookup asked for (and listing any others).
  void rejectUnknownKeys() const;

  [[noreturn]] void fail(const std::string& name, const std::string& what) const;
  // Fails naming `name` unless value > 0 (a value read from it, perhaps converted).
  void requirePositive(const std::string& name, double value) const;
  // The file this node was written in (one of an `extends` chain).
  const std::string& file() const { return file_; }
  // The file the key `name` of this mapping was written in.
  std::string fileOf(const std::string& name) const;
  std::string keyOf(const std::string& name) const;
  const std::string& key() const { return key_; }

 private:
  // Per mapping, by its key path: the names looked up in it.
  using KeysRead = std::map<std::string, std::set<std::string>>;
  // By key path: the file a subtree was written in, where it is not the top file. "" is the
  // fallback of a file that extends another: the base's keys not listed come from the base.
  using Origins = std::map<std::string, std::string>;
  YamlReader(YAML::Node node, std::string file, std::string key, std::shared_ptr<KeysRead> read,
             std::shared_ptr<const Origins> origins)
      : node_(std::move(node)),
        file_(std::move(file)),
        key_(std::move(key)),
        read_(std::move(read)),
        origins_(std::move(origins)) {}
  static YAML::Node loadExtended(const std::string& path, Origins& origins, int depth);
  YamlReader nested(YAML::Node node, const std::string& key) const;
  void collectUnknown(const YAML::Node& node, const std::string& key, std::vector<std::string>& out) const;

  YAML::Node node_;
  std::string file_;
  std::string key_;
  std::shared_ptr<KeysRead> read_;
  std::shared_ptr<const Origins> origins_;
};

}  // namespace shelf
