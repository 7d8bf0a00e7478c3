// Shard files of the studies: reading, kind, merging (see study_files.hpp).
#include "gerotor/study_files.hpp"

#include <nlohmann/json.hpp>

#include "gerotor/file_io.hpp"

namespace gerotor {

std::vector<StudyFile> read_study_files(const std::vector<std::string>& paths) {
  std::vector<StudyFile> files;
  files.reserve(paths.size());
  for (const auto& path : paths) files.push_back({path, read_file_bounded(path, std::size_t{1} << 30, "file")});
  return files;
}

StudyFileKind study_file_kind(const std::string& text) {
  std::string format;
  try {
    format = nlohmann::json::parse(text).value("format", "");
  } catch (const nlohmann::json::exception&) {
    return StudyFileKind::unknown;
  }
  if (format == "gerotor-studio-sweep") return StudyFileKind::sweep;
  if (format == "gerotor-studio-tolerance-run") return StudyFileKind::tolerance_run;
  if (format == "gerotor-studio-optimization-run") return StudyFileKind::optimization_run;
  return StudyFileKind::unknown;
}

std::string unknown_study_file_message(const std::string& name) {
  return "error: " + name +
         ": not a shard file of gerotor (expected the JSON of 'sweep --json', 'map --json', 'tolerance --run' or 'optimize --run')\n";
}

namespace {

std::string joined_names(const std::vector<std::string>& names) {
  std::string joined;
  for (const auto& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

/// Parses every file with `read`, then joins the runs with `merge`; the first failure is kept with its file.
template <class Run, class Read, class Merge>
MergedStudy<Run> merge_files(const std::vector<StudyFile>& files, Read read, Merge merge) {
  MergedStudy<Run> merged;
  std::vector<Run> shards;
  for (const StudyFile& file : files) {
    Result<Run> shard = read(file.text);
    if (!shard) {
      merged.failed = file.name;
      merged.diagnostics = shard.diagnostics();
      return merged;
    }
    if (shard->cancelled) merged.cancelled_files.push_back(file.name);
    shards.push_back(std::move(shard).value());
  }
  Result<Run> whole = merge(std::move(shards));
  if (!whole) {
    std::vector<std::string> names;
    for (const StudyFile& file : files) names.push_back(file.name);
    merged.failed = joined_names(names);
    merged.diagnostics = whole.diagnostics();
    return merged;
  }
  merged.run = std::move(whole).value();
  return merged;
}

}  // namespace

MergedStudy<SweepResult> merge_sweep_files(const std::vector<StudyFile>& files) {
  return merge_files<SweepResult>(files, sweep_from_json, merge_sweeps);
}

MergedStudy<ToleranceRun> merge_tolerance_files(const std::vector<StudyFile>& files) {
  return merge_files<ToleranceRun>(files, tolerance_run_from_json, merge_tolerance_runs);
}

MergedStudy<OptimizationRun> merge_optimization_files(const std::vector<StudyFile>& files) {
  return merge_files<OptimizationRun>(files, optimization_run_from_json, merge_optimization_runs);
}

std::string cancelled_shards_message(const std::vector<std::string>& cancelled_files, std::size_t shard_files) {
  if (cancelled_files.empty()) return {};
  return "partial: merged study incomplete: " + std::to_string(cancelled_files.size()) + " of " + std::to_string(shard_files) +
         " shard file(s) were cancelled (stopped by Ctrl-C) before the end: " + joined_names(cancelled_files) +
         "; the outputs cover what they reached; rerun those shards for the whole study\n";
}

}  // namespace gerotor
