#include "cli.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace shelf::cli {

Args::Args(int argc, char** argv, const std::set<std::string>& options, const std::set<std::string>& flags) {
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "'");
    const std::string name = a.substr(2);
    if (flags.count(name)) {
      flags_.insert(name);
    } else if (options.count(name)) {
      if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
      values_[name] = argv[++i];
    } else {
      throw UsageError("unknown option '" + a + "'");
    }
  }
}

std::string Args::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double Args::number(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  try {
    std::size_t used = 0;
    const double v = std::stod(text(name), &used);
    if (used != text(name).size() || !std::isfinite(v)) throw std::invalid_argument("");
    return v;
  } catch (const std::exception&) {
    throw UsageError("--" + name + " expects a number, got '" + text(name) + "'");
  }
}

int Args::integer(const std::string& name, int fallback) const {
  const double v = number(name, fallback);
  if (std::floor(v) != v) throw UsageError("--" + name + " expects an integer, got '" + text(name) + "'");
  return static_cast<int>(v);
}

std::vector<int> Args::range(const std::string& name, const std::string& fallback) const {
  const std::string t = text(name, fallback);
  try {
    const auto dash = t.find('-');
    const int lo = std::stoi(t.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : std::stoi(t.substr(dash + 1));
    if (hi < lo) throw std::invalid_argument("");
    std::vector<int> out;
    for (int n = lo; n <= hi; ++n) out.push_back(n);
    return out;
  } catch (const std::exception&) {
    throw UsageError("--" + name + " expects N or LO-HI, got '" + t + "'");
  }
}

std::vector<std::string> Args::list(const std::string& name, const std::string& fallback) const {
  std::vector<std::string> out;
  std::stringstream in(text(name, fallback));
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string Json::quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

Json& Json::key(const std::string& k) {
  if (!first_) body_ << ", ";
  first_ = false;
  body_ << quote(k) << ": ";
  return *this;
}

Json& Json::add(const std::string& k, double v) {
  key(k);
  if (std::isfinite(v))
    body_ << std::setprecision(10) << v;
  else
    body_ << "null";
  return *this;
}
Json& Json::add(const std::string& k, int v) {
  key(k).body_ << v;
  return *this;
}
Json& Json::add(const std::string& k, long v) {
  key(k).body_ << v;
  return *this;
}
Json& Json::add(const std::string& k, bool v) {
  key(k).body_ << (v ? "true" : "false");
  return *this;
}
Json& Json::add(const std::string& k, const std::string& v) {
  key(k).body_ << quote(v);
  return *this;
}
Json& Json::add(const std::string& k, const std::vector<int>& v) {
  key(k).body_ << '[';
  for (std::size_t i = 0; i < v.size(); ++i) body_ << (i ? ", " : "") << v[i];
  body_ << ']';
  return *this;
}
Json& Json::addRaw(const std::string& k, const std::string& json) {
  key(k).body_ << json;
  return *this;
}

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

bool wantsHelp(int argc, char** argv, const std::string& usage) {
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << usage << "\n";
      return true;
    }
  return false;
}

Context loadContext(const Args& args) {
  Context c;
  c.config = loadConfig(args.text("scene", defaultScenePath()));
  if (args.has("nodes")) {
    c.config.roadmap.nodes = args.integer("nodes", c.config.roadmap.nodes);
    if (c.config.roadmap.nodes < 10) throw UsageError("--nodes must be at least 10");
  }
  c.robot = RobotModel::load(c.config.robot);
  return c;
}

}  // namespace shelf::cli
