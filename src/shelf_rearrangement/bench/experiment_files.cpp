#include "shelf_rearrangement/bench/experiment_files.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "shelf_rearrangement/util/input_error.h"
#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {
namespace {

// The tallies of one object count, as f(key, field).
template <class Counts, class F>
void forEachCount(Counts& c, F&& f) {
  f("seeds", c.seeds);
  f("monotone", c.monotone);
  f("nonmonotone", c.nonmonotone);
  f("ungraspable", c.ungraspable);
  f("undecided", c.undecided);
}

// Everything but the shard and the thread count must agree between slices.
bool sameExperiment(const ExperimentConfig& a, const ExperimentConfig& b) {
  return a.kind == b.kind && a.objects == b.objects && a.instances == b.instances && a.time_limit == b.time_limit &&
         a.methods == b.methods && a.classify_time_limit == b.classify_time_limit && a.max_seeds == b.max_seeds &&
         a.shards == b.shards;
}

// The tallies as one list: object count, then its counts, per object count.
std::vector<int> countValues(const std::map<int, SelectionCounts>& counts) {
  std::vector<int> v;
  for (const auto& [n, c] : counts) {
    v.push_back(n);
    forEachCount(c, [&](const char*, int x) { v.push_back(x); });
  }
  return v;
}

bool sameSelection(const ExperimentRecord& a, const ExperimentRecord& b) {
  if (a.instances.size() != b.instances.size() || countValues(a.counts) != countValues(b.counts)) return false;
  for (std::size_t i = 0; i < a.instances.size(); ++i)
    if (a.instances[i].objects != b.instances[i].objects || a.instances[i].seed != b.instances[i].seed) return false;
  return true;
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

template <class T>
void parseCell(const std::string& path, int row, const std::string& column, const std::string& text, T& out) {
  std::istringstream in(text);
  in >> out;
  if (!in || !in.eof())
    throw InputError(path, "row " + std::to_string(row) + ", column " + column, "cannot read '" + text + "'");
}

}  // namespace

void writeExperimentFile(const ExperimentRecord& record, const std::string& path) {
  const ExperimentConfig& c = record.config;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "experiment" << YAML::Value << experimentName(c.kind);
  out << YAML::Key << "objects" << YAML::Value << YAML::Flow << c.objects;
  out << YAML::Key << "instances" << YAML::Value << c.instances;
  out << YAML::Key << "time_limit" << YAML::Value << c.time_limit;
  out << YAML::Key << "methods" << YAML::Value << YAML::Flow << c.methods;
  out << YAML::Key << "jobs" << YAML::Value << c.jobs;
  out << YAML::Key << "classify_time_limit" << YAML::Value << c.classify_time_limit;
  out << YAML::Key << "max_seeds" << YAML::Value << c.max_seeds;
  out << YAML::Key << "shard" << YAML::Value << c.shard;
  out << YAML::Key << "shards" << YAML::Value << c.shards;
  out << YAML::Key << "selected" << YAML::Comment("[objects, seed] in the order of the runs") << YAML::Value
      << YAML::BeginSeq;
  for (const ClassifiedInstance& i : record.instances)
    out << YAML::Flow << YAML::BeginSeq << i.objects << i.seed << YAML::EndSeq;
  out << YAML::EndSeq;
  out << YAML::Key << "classified" << YAML::Value << YAML::BeginSeq;
  for (const auto& [n, counts] : record.counts) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "objects" << YAML::Value << n;
    forEachCount(counts, [&](const char* key, int v) { out << YAML::Key << key << YAML::Value << v; });
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  std::ofstream file(path);
  file << out.c_str() << "\n";
  if (!file) throw std::runtime_error("cannot write " + path);
}

ExperimentRecord readExperimentFile(const std::string& path) {
  const YamlReader y = YamlReader::parseFile(path);
  ExperimentRecord r;
  ExperimentConfig& c = r.config;
  const std::optional<ExperimentKind> kind = experimentNamed(y.text("experiment"));
  if (!kind || *kind == ExperimentKind::Soak) y.fail("experiment", "expected ablation, monotone or nonmonotone");
  c.kind = *kind;
  c.objects.clear();
  for (double n : y.numbers("objects")) c.objects.push_back(static_cast<int>(n));
  c.instances = y.integer("instances");
  c.time_limit = y.number("time_limit");
  c.methods = y.texts("methods");
  c.jobs = y.integer("jobs");
  c.classify_time_limit = y.number("classify_time_limit");
  c.max_seeds = y.integer("max_seeds");
  c.shard = y.integer("shard");
  c.shards = y.integer("shards");
  if (c.shards < 1 || c.shard < 1 || c.shard > c.shards) y.fail("shard", "expected 1 <= shard <= shards");
  const YamlReader selected = y.child("selected");
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const std::vector<double> pair = selected.at(i).asNumbers();
    if (pair.size() != 2) selected.fail(std::to_string(i), "expected [objects, seed]");
    r.instances.push_back({static_cast<int>(pair[0]), static_cast<unsigned>(pair[1])});
  }
  const YamlReader classified = y.child("classified");
  for (std::size_t i = 0; i < classified.size(); ++i) {
    const YamlReader entry = classified.at(i);
    forEachCount(r.counts[entry.integer("objects")], [&](const char* key, int& v) { v = entry.integer(key); });
  }
  y.rejectUnknownKeys();
  return r;
}

std::vector<RunRecord> readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "header", "the file is empty");
  const std::vector<std::string> header = splitCsvLine(line);
  std::vector<RunRecord> records;
  for (int row = 1; std::getline(in, line); ++row) {
    const std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() != header.size())
      throw InputError(path, "row " + std::to_string(row),
                       std::to_string(cells.size()) + " cells, the header names " + std::to_string(header.size()));
    RunRecord r;
    for (std::size_t k = 0; k < header.size(); ++k) {
      const std::string& column = header[k];
      const std::string& text = cells[k];
      if (column == "experiment") {
        const std::optional<ExperimentKind> kind = experimentNamed(text);
        if (!kind) throw InputError(path, "row " + std::to_string(row) + ", column experiment", "unknown: " + text);
        r.experiment = *kind;
      } else if (column == "objects") {
        parseCell(path, row, column, text, r.objects);
      } else if (column == "seed") {
        parseCell(path, row, column, text, r.seed);
      } else if (column == "method") {
        r.method = text;
      } else if (column == "labeled") {
        parseCell(path, row, column, text, r.labeled);
      } else if (column == "solved") {
        bool solved = false;
        parseCell(path, row, column, text, solved);
        r.status = solved ? PlanStatus::Solved : PlanStatus::TimeLimit;
      } else if (column != "validated") {
        bool known = false;
        r.stats.forEachField([&](const char*, const char* name, auto&& value) {
          if (!name || column != name) return;
          parseCell(path, row, column, text, value);
          known = true;
        });
        if (!known) throw InputError(path, "header", "unknown column '" + column + "'");
      }
    }
    records.push_back(std::move(r));
  }
  return records;
}

MergedExperiment mergeShards(const std::vector<std::string>& folders) {
  if (folders.empty()) throw InputError("", "", "no slice folders given");
  std::vector<ExperimentRecord> slices;
  std::vector<std::vector<RunRecord>> runs;
  std::vector<std::string> names;
  for (const std::string& folder : folders) {
    slices.push_back(readExperimentFile(folder + "/experiment.yaml"));
    runs.push_back(readCsv(folder + "/results.csv"));
    names.push_back(folder + "/experiment.yaml");
  }
  const ExperimentRecord& first = slices.front();
  const int n = first.config.shards;
  std::vector<int> slice_of(static_cast<std::size_t>(n), -1);  // shard - 1 -> index into slices
  for (std::size_t s = 0; s < slices.size(); ++s) {
    const ExperimentConfig& c = slices[s].config;
    if (!sameExperiment(c, first.config))
      throw InputError(names[s], "", "run with other settings than " + names.front());
    if (!sameSelection(slices[s], first))
      throw InputError(names[s], "selected", "other instances than in " + names.front());
    int& slot = slice_of[static_cast<std::size_t>(c.shard - 1)];
    if (slot >= 0) throw InputError(names[s], "shard", "slice " + std::to_string(c.shard) + " given twice");
    slot = static_cast<int>(s);
  }
  for (int k = 0; k < n; ++k)
    if (slice_of[static_cast<std::size_t>(k)] < 0)
      throw InputError(names.front(), "shards",
                       "slice " + std::to_string(k + 1) + " of " + std::to_string(n) + " is missing");
  MergedExperiment merged;
  merged.record = first;
  merged.record.config.shard = merged.record.config.shards = 1;
  const std::vector<ExperimentJob> jobs = experimentJobs(first.config, first.instances);
  std::vector<std::size_t> next(slices.size(), 0);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const std::size_t s = static_cast<std::size_t>(slice_of[i % static_cast<std::size_t>(n)]);
    const std::string csv = folders[s] + "/results.csv";
    if (next[s] >= runs[s].size()) throw InputError(csv, "", "ends before the runs of its slice");
    const RunRecord& r = runs[s][next[s]++];
    if (r.objects != jobs[i].instance.objects || r.seed != jobs[i].instance.seed || r.labeled != jobs[i].labeled)
      throw InputError(csv, "row " + std::to_string(next[s]), "not the run its slice planned there");
    merged.records.push_back(r);
  }
  for (std::size_t s = 0; s < slices.size(); ++s)
    if (next[s] != runs[s].size())
      throw InputError(folders[s] + "/results.csv", "", "holds more runs than its slice planned");
  return merged;
}

}  // namespace shelf
