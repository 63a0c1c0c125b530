#include "shelf_rearrangement/util/yaml_reader.h"

#include <cmath>
#include <filesystem>

#include "shelf_rearrangement/util/file_paths.h"

namespace shelf {

namespace {

std::string joinKey(const std::string& parent, const std::string& name) {
  if (parent.empty()) return name;
  if (!name.empty() && name[0] == '[') return parent + name;
  return parent + "." + name;
}

// True when `key` is `prefix` or lies under it ("a.b" and "a.b[0]" under "a.b", not "a.bc").
bool under(const std::string& key, const std::string& prefix) {
  if (key.compare(0, prefix.size(), prefix) != 0) return false;
  return key.size() == prefix.size() || prefix.empty() || key[prefix.size()] == '.' || key[prefix.size()] == '[';
}

// Lays `over` (written in over_file) onto `base` at key path `key`: mappings merge, anything
// else replaces, and each replaced subtree is recorded as written in over_file.
void overlay(YAML::Node base, const YAML::Node& over, const std::string& key, const std::string& over_file,
             std::map<std::string, std::string>& origins) {
  for (const auto& entry : over) {
    // Keys are merged by name: one that is not a string has none.
    if (!entry.first.IsScalar()) throw InputError(over_file, key, "a key that is not a string");
    const std::string name = entry.first.Scalar();
    const std::string path = joinKey(key, name);
    YAML::Node below = base[name];
    if (below && below.IsMap() && entry.second.IsMap()) {
      overlay(below, entry.second, path, over_file, origins);
      continue;
    }
    for (auto it = origins.lower_bound(path); it != origins.end() && under(it->first, path);) it = origins.erase(it);
    base[name] = entry.second;
    origins[path] = over_file;
  }
}

// The file the key path was written in: its nearest recorded ancestor's, else `fallback`.
std::string originOf(const std::map<std::string, std::string>& origins, std::string path, const std::string& fallback) {
  for (;;) {
    if (const auto it = origins.find(path); it != origins.end()) return it->second;
    if (path.empty()) return fallback;
    const auto cut = path.find_last_of(".[");
    path = cut == std::string::npos ? std::string() : path.substr(0, cut);
  }
}

// Why `path` cannot be read as a YAML file, or "" when it can. A device or a folder is no YAML
// file (and /dev/zero would be read for ever).
std::string unreadable(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return "cannot open file";
  if (!std::filesystem::is_regular_file(path, error)) return "not a regular file";
  return "";
}

}  // namespace

YAML::Node YamlReader::loadExtended(const std::string& path, Origins& origins, int depth) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot open file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsMap()) throw InputError(path, "", "expected a mapping at the top level");
  const YAML::Node extends = root["extends"];
  if (!extends) return root;
  if (!extends.IsScalar() || extends.Scalar().empty()) throw InputError(path, "extends", "expected a file name");
  // Deeper than any sensible chain: a file that extends itself, directly or not.
  if (depth >= 8) throw InputError(path, "extends", "more than 8 files deep (a file that extends itself?)");
  const std::string base_path = resolveRelative(path, extends.Scalar());
  // A base that cannot be read is the extending file's mistake: the error names that file.
  if (const std::string why = unreadable(base_path); !why.empty())
    throw InputError(path, "extends", base_path + ": " + why);
  YAML::Node base = loadExtended(base_path, origins, depth + 1);
  origins.emplace("", base_path);  // kept when the base extends a file in its turn
  root.remove("extends");
  overlay(base, root, "", path, origins);
  return base;
}

YamlReader YamlReader::parseFile(const std::string& path) {
  if (const std::string why = unreadable(path); !why.empty()) throw InputError(path, "", why);
  auto origins = std::make_shared<Origins>();
  YAML::Node root = loadExtended(path, *origins, 0);
  return YamlReader(root, path, "", std::make_shared<KeysRead>(), std::move(origins));
}

std::string YamlReader::fileOf(const std::string& name) const { return originOf(*origins_, keyOf(name), file_); }

YamlReader YamlReader::nested(YAML::Node node, const std::string& key) const {
  return YamlReader(std::move(node), originOf(*origins_, key, file_), key, read_, origins_);
}

std::string YamlReader::keyOf(const std::string& name) const { return joinKey(key_, name); }

void YamlReader::fail(const std::string& name, const std::string& what) const {
  // A value checked after it was read may come from a file this one's mapping was laid over.
  if (!name.empty()) throw InputError(fileOf(name), keyOf(name), what);
  throw InputError(file_, key_, what);
}

void YamlReader::requirePositive(const std::string& name, double value) const {
  if (!(value > 0.0)) fail(name, "must be positive");
}

bool YamlReader::has(const std::string& name) const {
  if (!node_.IsMap()) return false;
  (*read_)[key_].insert(name);  // a known key, even when its value is null
  return node_[name] && !node_[name].IsNull();
}

YamlReader YamlReader::child(const std::string& name) const {
  if (!node_.IsMap()) fail("", "expected a mapping");
  (*read_)[key_].insert(name);
  YAML::Node c = node_[name];
  if (!c || c.IsNull()) {
    // The keys that are there: a misspelt one ("strat" for "start") shows beside the name.
    std::string present;
    for (const auto& entry : node_)
      if (entry.first.IsScalar()) present += (present.empty() ? " (present: " : ", ") + entry.first.Scalar();
    fail(name, "missing key" + (present.empty() ? present : present + ")"));
  }
  return nested(c, keyOf(name));
}

void YamlReader::collectUnknown(const YAML::Node& node, const std::string& key, std::vector<std::string>& out) const {
  if (node.IsSequence())
    for (std::size_t i = 0; i < node.size(); ++i) collectUnknown(node[i], key + "[" + std::to_string(i) + "]", out);
  if (!node.IsMap()) return;
  const auto read = read_->find(key);
  for (const auto& entry : node) {
    const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "(a key that is not a string)";
    const std::string path = joinKey(key, name);
    if (read == read_->end() || read->second.count(name) == 0)
      out.push_back(path);
    else
      collectUnknown(entry.second, path, out);
  }
}

void YamlReader::rejectUnknownKeys() const {
  std::vector<std::string> unknown;
  collectUnknown(node_, key_, unknown);
  if (unknown.empty()) return;
  std::string what = "unknown key";
  for (std::size_t i = 1; i < unknown.size(); ++i) what += (i == 1 ? " (also unknown: " : ", ") + unknown[i];
  if (unknown.size() > 1) what += ")";
  throw InputError(originOf(*origins_, unknown.front(), file_), unknown.front(), what);
}

std::size_t YamlReader::size() const {
  if (!node_.IsSequence()) fail("", "expected a sequence");
  return node_.size();
}

YamlReader YamlReader::at(std::size_t index) const {
  if (!node_.IsSequence() || index >= node_.size()) fail("", "expected a sequence element");
  return nested(node_[index], key_ + "[" + std::to_string(index) + "]");
}

double YamlReader::asNumber() const {
  if (!node_.IsScalar()) fail("", "expected a number");
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("", "expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("", "expected a finite number");
  return v;
}

std::vector<double> YamlReader::asNumbers() const {
  if (!node_.IsSequence()) fail("", "expected a sequence of numbers");
  std::vector<double> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).asNumber());
  return out;
}

double YamlReader::number(const std::string& name) const { return child(name).asNumber(); }

double YamlReader::numberOr(const std::string& name, double fallback) const {
  return has(name) ? number(name) : fallback;
}

int YamlReader::integer(const std::string& name) const {
  const double v = number(name);
  if (std::floor(v) != v || std::abs(v) > 2e9) fail(name, "expected an integer");
  return static_cast<int>(v);
}

int YamlReader::integerOr(const std::string& name, int fallback) const { return has(name) ? integer(name) : fallback; }

bool YamlReader::flagOr(const std::string& name, bool fallback) const {
  if (!has(name)) return fallback;
  YamlReader c = child(name);
  try {
    return c.node_.as<bool>();
  } catch (const YAML::Exception&) {
    c.fail("", "expected true or false");
  }
}

std::string YamlReader::text(const std::string& name) const {
  YamlReader c = child(name);
  if (!c.node_.IsScalar()) c.fail("", "expected a string");
  return c.node_.Scalar();
}

std::string YamlReader::textOr(const std::string& name, const std::string& fallback) const {
  return has(name) ? text(name) : fallback;
}

std::vector<double> YamlReader::numbers(const std::string& name) const { return child(name).asNumbers(); }

std::vector<double> YamlReader::numbers(const std::string& name, std::size_t expected_size) const {
  std::vector<double> v = numbers(name);
  if (v.size() != expected_size)
    fail(name, "expected " + std::to_string(expected_size) + " numbers, got " + std::to_string(v.size()));
  return v;
}

Eigen::Vector3d YamlReader::vector3(const std::string& name) const {
  const auto v = fixedNumbers<3>(name);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::vector<std::string> YamlReader::texts(const std::string& name) const { return child(name).asTexts(); }

std::vector<std::string> YamlReader::asTexts() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < size(); ++i) {
    YamlReader e = at(i);
    if (!e.node_.IsScalar()) e.fail("", "expected a string");
    out.push_back(e.node_.Scalar());
  }
  return out;
}

}  // namespace shelf
