#pragma once
// Small pieces every `rearrange` subcommand shares: argument parsing, a JSON line writer,
// subcommand registration and config loading.
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/task/config.h"

namespace shelf::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `--key value` options and `--flag` switches. Every option a command reads must be declared;
// anything else on the command line is a usage error.
class Args {
 public:
  Args(int argc, char** argv, const std::set<std::string>& options, const std::set<std::string>& flags);
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string text(const std::string& name, const std::string& fallback = "") const;
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;
  // "6-12" or "9" -> {6, ..., 12}
  std::vector<int> range(const std::string& name, const std::string& fallback) const;
  std::vector<std::string> list(const std::string& name, const std::string& fallback) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

// One JSON object written on a single line, keys in insertion order.
class Json {
 public:
  Json& add(const std::string& key, double v);
  Json& add(const std::string& key, int v);
  Json& add(const std::string& key, long v);
  Json& add(const std::string& key, bool v);
  Json& add(const std::string& key, const std::string& v);
  Json& add(const std::string& key, const char* v) { return add(key, std::string(v)); }
  Json& add(const std::string& key, const std::vector<int>& v);  // [1, 2, 3]
  Json& addRaw(const std::string& key, const std::string& json);
  std::string str() const { return "{" + body_.str() + "}"; }
  static std::string quote(const std::string& s);

 private:
  Json& key(const std::string& k);
  std::ostringstream body_;
  bool first_ = true;
};

struct Command {
  std::string name;
  std::string summary;
  std::string usage;  // printed by --help
  std::function<int(int argc, char** argv)> run;
};
std::vector<Command>& commands();
struct Register {
  explicit Register(Command c) { commands().push_back(std::move(c)); }
};

// True when --help was asked for: prints the usage and the caller returns 0.
bool wantsHelp(int argc, char** argv, const std::string& usage);

// --scene (default: the package's config/shelf_scene.yaml) with --nodes where the command takes it
// (roadmap.nodes), loaded with its robot.
struct Context {
  Config config;
  std::shared_ptr<const RobotModel> robot;
};
Context loadContext(const Args& args);

}  // namespace shelf::cli
