#pragma once
// An experiment's files beyond results.csv and summary.md: experiment.yaml (its configuration,
// the instances its classification selected and the tallies), read back with results.csv to
// join the slices of a sharded experiment (`rearrange bench --shard I/N`, `rearrange bench merge`).
#include <map>
#include <string>
#include <vector>

#include "shelf_rearrangement/bench/experiment.h"

namespace shelf {

// What one run of `rearrange bench --experiment` (a slice of it, when sharded) was asked and
// what its classification selected. The classification is the same in every slice.
struct ExperimentRecord {
  ExperimentConfig config;
  std::vector<ClassifiedInstance> instances;  // in the order runExperiment planned them
  std::map<int, SelectionCounts> counts;
};

void writeExperimentFile(const ExperimentRecord& record, const std::string& path);
ExperimentRecord readExperimentFile(const std::string& path);  // InputError naming the file and key

// results.csv back into records: the run's columns and the figures PlanStatistics names a column
// for (the rest stay at their defaults). A run not solved reads back as PlanStatus::TimeLimit.
std::vector<RunRecord> readCsv(const std::string& path);

// The slices 1..N of one sharded experiment, each a folder with experiment.yaml and
// results.csv, joined in the order an unsharded run writes them. InputError when a slice is
// missing or repeated, the slices were run with other settings or selected other instances, or
// a results.csv does not hold its slice's runs.
struct MergedExperiment {
  ExperimentRecord record;  // shard 1 of 1
  std::vector<RunRecord> records;
};
MergedExperiment mergeShards(const std::vector<std::string>& folders);

}  // namespace shelf
